#include "granref/scene/tile.hpp"

#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

namespace granref {

System tile_system(const System& s, int nx, int ny) {
  if (!s.history.empty())
    throw std::invalid_argument("tiling a state with contact histories (friction) is not supported: each history "
                                "would have to be re-keyed to the copies' pairs across the periodic faces");
  if (nx < 1 || ny < 1) throw std::invalid_argument("tile: nx and ny must be >= 1");
  const double Lx = s.box.Lx, Ly = s.box.Ly;
  System t = s;
  t.box.Lx = Lx * nx;
  t.box.Ly = Ly * ny;
  t.p = Particles{};
  auto copy_range = [&](std::size_t begin, std::size_t end) {
    const std::size_t first = t.p.size();
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a)
        for (std::size_t i = begin; i < end; ++i) {
          t.p.add(s.p.x[i] + a * Lx, s.p.y[i] + b * Ly, s.p.z[i], s.p.body[i]);
          t.p.vx.back() = s.p.vx[i]; t.p.vy.back() = s.p.vy[i]; t.p.vz.back() = s.p.vz[i];
          t.p.wx.back() = s.p.wx[i]; t.p.wy.back() = s.p.wy[i]; t.p.wz.back() = s.p.wz[i];
        }
    return std::make_pair(first, t.p.size());
  };
  std::tie(std::ignore, t.n_grains) = copy_range(0, s.n_grains);
  std::tie(t.bottom_begin, t.bottom_end) = copy_range(s.bottom_begin, s.bottom_end);
  if (s.top.present) {
    std::tie(t.top.begin, t.top.end) = copy_range(s.top.begin, s.top.end);
    t.top.ox.clear(); t.top.oy.clear(); t.top.oz.clear();
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a)
        for (std::size_t k = 0; k < s.top.ox.size(); ++k) {
          t.top.ox.push_back(s.top.ox[k] + a * Lx);
          t.top.oy.push_back(s.top.oy[k] + b * Ly);
          t.top.oz.push_back(s.top.oz[k]);
        }
    t.top.M = s.top.M * nx * ny;
  }
  t.pressure_force = s.pressure_force * nx * ny;
  t.last = ForceSummary{};
  return t;
}

Params tile_params(const Params& P, int nx, int ny) {
  if (nx < 1 || ny < 1) throw std::invalid_argument("tile: nx and ny must be >= 1");
  const long long N = static_cast<long long>(P.scene.N) * nx * ny;
  if (N > std::numeric_limits<int>::max())
    throw std::invalid_argument("tile: scene.N = " + std::to_string(N) + " grains after tiling exceeds the int range");
  Params T = P;
  T.scene.N = int(N);
  T.scene.Lx = P.scene.Lx * nx;
  T.scene.Ly = P.scene.Ly * ny;
  T.scene.top_plate_mass = P.scene.top_plate_mass * nx * ny;
  return T;
}

}  // namespace granref
