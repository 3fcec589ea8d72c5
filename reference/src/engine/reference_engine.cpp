#include "granref/engine/reference_engine.hpp"

#include <algorithm>
#include <cmath>

#include "granref/contact/contact_law.hpp"

namespace granref {
namespace {

// For every pair i < j of interacting particles, in ascending order:
// separation by the minimum image (positions are unwrapped; z periodic when box.Lz > 0), and
// if the spheres overlap, the contact law (contact_law.hpp) of the model's sub-models L.
template <class L>
ForceSummary all_pairs(Particles& p, const Box& box, const contact::ContactModel& law, const ContactHistory& history,
                       ContactHistory& next, double dt_history) {
  const std::size_t n = p.size();
  ForceSummary sum;
  HistoryCursor cursor(history);
  const double d = law.d;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!law.interacts_of(p.body[i], p.body[j])) continue;
      double dx = p.x[j] - p.x[i];
      double dy = p.y[j] - p.y[i];
      double dz = p.z[j] - p.z[i];
      box.minimum_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= d * d) continue;
      const double r = std::sqrt(r2);
      const double delta = d - r;
      sum.n_contacts += 1;
      sum.max_overlap = std::max(sum.max_overlap, delta);
      if (r == 0.0) continue;  // coincident centres: no normal; max_overlap = d trips the guard
      contact::PairKinematics k;
      k.n[0] = dx / r; k.n[1] = dy / r; k.n[2] = dz / r;
      k.delta = delta;
      k.dv[0] = p.vx[j] - p.vx[i]; k.dv[1] = p.vy[j] - p.vy[i]; k.dv[2] = p.vz[j] - p.vz[i];
      k.v_n = k.dv[0] * k.n[0] + k.dv[1] * k.n[1] + k.dv[2] * k.n[2];
      const std::uint64_t key = pair_key(std::uint32_t(i), std::uint32_t(j));
      const double w_i[3] = {p.wx[i], p.wy[i], p.wz[i]}, w_j[3] = {p.wx[j], p.wy[j], p.wz[j]};
      const HistoryEntry old = L::friction ? cursor.find_entry(key) : HistoryEntry{};
      const contact::PairForce c = contact::pair_force<L>(law, k, law.eta_of(p.body[i], p.body[j]),
                                                          law.m_eff_of(p.body[i], p.body[j]), w_i, w_j, old.xi,
                                                          old.roll, dt_history);
      p.fx[j] += c.f[0]; p.fy[j] += c.f[1]; p.fz[j] += c.f[2];
      p.fx[i] -= c.f[0]; p.fy[i] -= c.f[1]; p.fz[i] -= c.f[2];
      sum.U_elastic += c.U_n;
      sum.P_dissipation += c.P_n;
      if constexpr (L::friction) {
        p.tx[i] += c.torque[0]; p.ty[i] += c.torque[1]; p.tz[i] += c.torque[2];
        p.tx[j] += c.torque[0]; p.ty[j] += c.torque[1]; p.tz[j] += c.torque[2];
        sum.U_tangential += c.U_t;
        sum.P_tangential += c.P_t;
        sum.E_slide += c.E_slide;
        sum.n_sliding += c.sliding;
        sum.n_near_limit += c.near_limit;
        if constexpr (L::rolling) {
          p.tx[i] += c.torque_roll[0]; p.ty[i] += c.torque_roll[1]; p.tz[i] += c.torque_roll[2];
          p.tx[j] -= c.torque_roll[0]; p.ty[j] -= c.torque_roll[1]; p.tz[j] -= c.torque_roll[2];
          sum.U_rolling += c.U_r;
          sum.P_rolling += c.P_r;
          sum.E_slide_rolling += c.E_slide_r;
          next.push_back(key, c.xi, c.roll);
        } else {
          next.push_back(key, c.xi[0], c.xi[1], c.xi[2]);
        }
      }
    }
  }
  return sum;
}

}  // namespace

ForceSummary ReferenceEngine::compute_forces(Particles& p, const ContactHistory& history, ContactHistory& next,
                                             double dt_history) {
  std::fill(p.fx.begin(), p.fx.end(), 0.0);
  std::fill(p.fy.begin(), p.fy.end(), 0.0);
  std::fill(p.fz.begin(), p.fz.end(), 0.0);
  next.clear();
  if (model_.friction()) {
    std::fill(p.tx.begin(), p.tx.end(), 0.0);
    std::fill(p.ty.begin(), p.ty.end(), 0.0);
    std::fill(p.tz.begin(), p.tz.end(), 0.0);
  }
  return contact::dispatch(model_, [&](auto law) {
    return all_pairs<decltype(law)>(p, box_, model_, history, next, dt_history);
  });
}

std::vector<std::pair<int, int>> ReferenceEngine::contact_pairs(const Particles& p) {
  std::vector<std::pair<int, int>> out;
  const double d = model_.d;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (!model_.interacts_of(p.body[i], p.body[j])) continue;
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      box_.minimum_image(dx, dy, dz);
      if (dx * dx + dy * dy + dz * dz < d * d) out.emplace_back(int(i), int(j));
    }
  return out;
}

}  // namespace granref
