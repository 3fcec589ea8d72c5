#include "granref/engine/reference_engine.hpp"

#include <algorithm>
#include <cmath>

#include "granref/contact/dispatch.hpp"
#include "granref/engine/array_sum.hpp"

namespace granref {
namespace {

// For every pair i < j of interacting particles, in ascending order:
// separation by the minimum image (positions are unwrapped; z periodic when
// box.Lz > 0), and if the spheres touch (the law's contact test), the law
// L (contact_law.hpp): its result added to i and j by its sign rule, summed
// into the summary, its histories kept.
template <class L>
ForceSummary all_pairs(Particles& p, const Box& box, const contact::ContactModel& law, const ContactHistory& history,
                       ContactHistory& next, double dt_history) {
  const std::size_t n = p.size();
  ForceSummary sum;
  HistoryCursor cursor(history);
  contact::HistoryAppender kept{next};
  const typename L::Geometry geometry = L::geometry(law, p);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!law.interacts_of(p.body[i], p.body[j])) continue;
      double dx = p.x[j] - p.x[i];
      double dy = p.y[j] - p.y[i];
      double dz = p.z[j] - p.z[i];
      box.minimum_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (!geometry.touching(r2, i, j)) continue;
      const double r = std::sqrt(r2);
      const double delta = geometry.distance(i, j) - r;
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
      const HistoryEntry old = L::history_width > 0 ? cursor.find_entry(key) : HistoryEntry{};
      const auto c = L::evaluate(law, k, L::inputs(law, law.pair_constants(p, i, j), p, i, j), w_i, w_j, old.xi, old.roll,
                                 dt_history);
      L::on_pair(c, force_of(p, i), force_of(p, j), torque_of(p, i), torque_of(p, j));
      L::accumulate(c, sum);
      L::keep(c, key, kept);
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
  contact::dispatch(model_, [&](auto law) {
    using L = decltype(law);
    const typename L::Geometry geometry = L::geometry(model_, p);
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        if (!model_.interacts_of(p.body[i], p.body[j])) continue;
        double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
        box_.minimum_image(dx, dy, dz);
        if (geometry.touching(dx * dx + dy * dy + dz * dz, i, j)) out.emplace_back(int(i), int(j));
      }
  });
  return out;
}

}  // namespace granref
