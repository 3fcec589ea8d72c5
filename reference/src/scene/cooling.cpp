#include "granref/scene/cooling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "granref/core/random.hpp"

namespace granref {

System cooling_gas(const CoolingSpec& sp) {
  if (sp.N < 2) throw std::invalid_argument("cooling: N must be >= 2, got " + std::to_string(sp.N));
  if (!(sp.phi > 0.0 && sp.phi <= 0.3))
    throw std::invalid_argument("cooling: phi must be in (0, 0.3], got " + std::to_string(sp.phi));
  if (!(sp.T0 > 0.0)) throw std::invalid_argument("cooling: T0 must be > 0");
  const double d = sp.d, L = std::cbrt(sp.N * M_PI / 6.0 * d * d * d / sp.phi);
  System s;
  s.box = Box{L, L, L};
  s.m = sp.m;
  s.contact = contact::ContactTable::make(d, sp.k_n, sp.e, false, {1.0 / sp.m, 0.0, 0.0});
  Rng place(sp.seed, rng_stream::cooling_placement);
  std::vector<double> x, y, z;
  const long long max_tries = 1000LL * sp.N;
  for (long long tries = 0; int(x.size()) < sp.N; ++tries) {
    if (tries > max_tries) throw std::runtime_error("cooling: random sequential addition did not place every grain");
    const double px = place.uniform(0.0, L), py = place.uniform(0.0, L), pz = place.uniform(0.0, L);
    bool free = true;
    for (std::size_t k = 0; k < x.size() && free; ++k) {
      double dx = x[k] - px, dy = y[k] - py, dz = z[k] - pz;
      s.box.minimum_image(dx, dy, dz);
      free = dx * dx + dy * dy + dz * dz >= d * d;
    }
    if (!free) continue;
    x.push_back(px); y.push_back(py); z.push_back(pz);
  }
  for (int i = 0; i < sp.N; ++i) s.p.add(x[i], y[i], z[i], Body::grain);
  Rng vel(sp.seed, rng_stream::cooling_velocities);
  double cx = 0.0, cy = 0.0, cz = 0.0;
  for (int i = 0; i < sp.N; ++i) {
    s.p.vx[i] = vel.normal(); s.p.vy[i] = vel.normal(); s.p.vz[i] = vel.normal();
    cx += s.p.vx[i]; cy += s.p.vy[i]; cz += s.p.vz[i];
  }
  s.n_grains = std::size_t(sp.N);
  s.bottom_begin = s.bottom_end = s.n_grains;
  for (int i = 0; i < sp.N; ++i) { s.p.vx[i] -= cx / sp.N; s.p.vy[i] -= cy / sp.N; s.p.vz[i] -= cz / sp.N; }
  const double scale = std::sqrt(sp.T0 / granular_temperature(s));
  for (int i = 0; i < sp.N; ++i) { s.p.vx[i] *= scale; s.p.vy[i] *= scale; s.p.vz[i] *= scale; }
  return s;
}

double granular_temperature(const System& s) {
  const std::size_t n = s.n_grains;
  double cx = 0.0, cy = 0.0, cz = 0.0;
  for (std::size_t i = 0; i < n; ++i) { cx += s.p.vx[i]; cy += s.p.vy[i]; cz += s.p.vz[i]; }
  cx /= double(n); cy /= double(n); cz /= double(n);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ux = s.p.vx[i] - cx, uy = s.p.vy[i] - cy, uz = s.p.vz[i] - cz;
    sum += ux * ux + uy * uy + uz * uz;
  }
  return s.m * sum / (3.0 * double(n));
}

double flow_energy_fraction(const System& s, int nc) {
  const std::size_t n = s.n_grains, cells = std::size_t(nc) * nc * nc;
  double cx = 0.0, cy = 0.0, cz = 0.0;
  for (std::size_t i = 0; i < n; ++i) { cx += s.p.vx[i]; cy += s.p.vy[i]; cz += s.p.vz[i]; }
  cx /= double(n); cy /= double(n); cz /= double(n);
  std::vector<double> sx(cells, 0.0), sy(cells, 0.0), sz(cells, 0.0), count(cells, 0.0);
  double total = 0.0;
  auto bin = [nc](double v, double L) {
    const double w = v - L * std::floor(v / L);
    return std::min(nc - 1, int(w / L * nc));
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = std::size_t((bin(s.p.z[i], s.box.Lz) * nc + bin(s.p.y[i], s.box.Ly)) * nc + bin(s.p.x[i], s.box.Lx));
    const double ux = s.p.vx[i] - cx, uy = s.p.vy[i] - cy, uz = s.p.vz[i] - cz;
    sx[c] += ux; sy[c] += uy; sz[c] += uz; count[c] += 1.0;
    total += ux * ux + uy * uy + uz * uz;
  }
  double flow = 0.0;
  for (std::size_t c = 0; c < cells; ++c)
    if (count[c] > 0.0) flow += (sx[c] * sx[c] + sy[c] * sy[c] + sz[c] * sz[c]) / count[c];
  return flow / total;
}

}  // namespace granref
