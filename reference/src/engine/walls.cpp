#include "granref/engine/walls.hpp"

#include <algorithm>
#include <stdexcept>

#include "granref/contact/dispatch.hpp"
#include "granref/engine/array_sum.hpp"

namespace granref {
namespace {

template <class L>
ForceSummary walls_of_law(Particles& p, std::size_t n_grains, const std::vector<Wall>& walls,
                          const contact::ContactModel& law, const ContactHistory& history, ContactHistory& next,
                          double dt) {
  ForceSummary sum;
  HistoryCursor cursor(history);
  contact::HistoryAppender kept{next};
  for (std::size_t i = 0; i < n_grains; ++i) {
    const double R = law.radius_of(p, i);
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const Wall& wall = walls[w];
      const double h = double(wall.side) * (p.z[i] - wall.z);
      if (!(h < R)) continue;
      const double delta = R - h;
      sum.n_contacts += 1;
      sum.max_overlap = std::max(sum.max_overlap, delta);
      contact::PairKinematics k;
      k.n[0] = 0.0; k.n[1] = 0.0; k.n[2] = -double(wall.side);
      k.delta = delta;
      k.dv[0] = -p.vx[i]; k.dv[1] = -p.vy[i]; k.dv[2] = -p.vz[i];
      k.v_n = k.dv[0] * k.n[0] + k.dv[1] * k.n[1] + k.dv[2] * k.n[2];
      const std::uint64_t key = pair_key(std::uint32_t(i), std::uint32_t(w));
      const double w_i[3] = {p.wx[i], p.wy[i], p.wz[i]}, w_wall[3] = {0.0, 0.0, 0.0};
      const HistoryEntry old = L::history_width > 0 ? cursor.find_entry(key) : HistoryEntry{};
      const contact::PairConstants c = law.wall_constants(p, i);
      const auto r = L::evaluate(law, k, L::wall_inputs(law, c, R, p.material.empty() ? 0 : p.material[i], wall.material), w_i, w_wall, old.xi, old.roll, dt);
      L::on_i(r, force_of(p, i), torque_of(p, i));
      L::accumulate(r, sum);
      L::keep(r, key, kept);
    }
  }
  return sum;
}

}  // namespace

ForceSummary wall_forces(Particles& p, std::size_t n_grains, const std::vector<Wall>& walls,
                         const contact::ContactModel& model, const ContactHistory& history, ContactHistory& next,
                         double dt_history) {
  next.clear();
  if (walls.empty()) return {};
  return contact::dispatch(model, [&](auto law) {
    return walls_of_law<decltype(law)>(p, n_grains, walls, model, history, next, dt_history);
  });
}

void give_walls(System& s, std::vector<Wall> walls) {
  if (s.box.periodic_z()) throw std::invalid_argument("walls: the box is periodic in z; a wall needs z open");
  for (const Wall& w : walls)
    if (w.side != 1 && w.side != -1) throw std::invalid_argument("walls: a wall's side is +1 (floor) or -1 (ceiling)");
  if (!walls.empty() && !own_sizes(s)) {
    const std::size_t n = s.p.size();
    give_own_sizes(s, std::vector<double>(n, 0.5 * s.contact.d), std::vector<double>(n, s.m));
  }
  s.walls = std::move(walls);
  s.wall_history.clear();
}

void give_walls_and_gravity(System& s, const Params& P) {
  std::vector<Wall> walls;
  for (const WallParams& w : P.walls) walls.push_back(Wall{w.z, w.side == "ceiling" ? -1 : +1, w.material - 1});
  if (!walls.empty()) give_walls(s, std::move(walls));
  s.gravity[0] = P.gravity.x; s.gravity[1] = P.gravity.y; s.gravity[2] = P.gravity.z;
  if (gravity_on(s) && s.top.present)
    throw std::invalid_argument("[gravity] with a top plate: the plate's weight is not modelled (give the pressure instead)");
}

}  // namespace granref
