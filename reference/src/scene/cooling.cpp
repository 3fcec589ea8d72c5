#include "granref/contact/dispatch.hpp"
#include "granref/scene/cooling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "granref/core/random.hpp"

namespace granref {

namespace {
// The grains' mean velocity.
Velocity mean_velocity(const System& s) {
  const std::size_t n = s.n_grains;
  Velocity c{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) { c.x += s.p.vx[i]; c.y += s.p.vy[i]; c.z += s.p.vz[i]; }
  return {c.x / double(n), c.y / double(n), c.z / double(n)};
}

// Grain i's cell among n^3 equal cells of the periodic box.
std::size_t cell_of(const System& s, std::size_t i, int n) {
  auto bin = [&](double v, int axis) {
    const double L = s.box.length(axis);
    return std::min(n - 1, int((s.box.wrap(v, axis) - s.box.low(axis)) / L * n));
  };
  return std::size_t((bin(s.p.z[i], 2) * n + bin(s.p.y[i], 1)) * n + bin(s.p.x[i], 0));
}
}  // namespace

System build(const CoolingSpec& sp) {
  if (sp.N < 2) throw std::invalid_argument("cooling: N must be >= 2, got " + std::to_string(sp.N));
  if (!(sp.phi > 0.0 && sp.phi <= 0.3))
    throw std::invalid_argument("cooling: phi must be in (0, 0.3], got " + std::to_string(sp.phi));
  if (!(sp.T0 > 0.0)) throw std::invalid_argument("cooling: T0 must be > 0");
  const double d = sp.d, L = std::cbrt(sp.N * M_PI / 6.0 * d * d * d / sp.phi);
  System s;
  s.box = Box{L, L, L};
  s.m = sp.m;
  s.contact = contact::make_model(d, sp.k_n, sp.e, false, {1.0 / sp.m, 0.0, 0.0});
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
  for (int i = 0; i < sp.N; ++i) { s.p.vx[i] = vel.normal(); s.p.vy[i] = vel.normal(); s.p.vz[i] = vel.normal(); }
  s.n_grains = std::size_t(sp.N);
  s.bottom_begin = s.bottom_end = s.n_grains;
  const Velocity c = mean_velocity(s);
  for (int i = 0; i < sp.N; ++i) { s.p.vx[i] -= c.x; s.p.vy[i] -= c.y; s.p.vz[i] -= c.z; }
  const double scale = std::sqrt(sp.T0 / granular_temperature(s));
  for (int i = 0; i < sp.N; ++i) { s.p.vx[i] *= scale; s.p.vy[i] *= scale; s.p.vz[i] *= scale; }
  return s;
}


double granular_temperature(const System& s) {
  const Velocity c = mean_velocity(s);
  double sum = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    const double ux = s.p.vx[i] - c.x, uy = s.p.vy[i] - c.y, uz = s.p.vz[i] - c.z;
    sum += ux * ux + uy * uy + uz * uz;
  }
  return s.m * sum / (3.0 * double(s.n_grains));
}

double flow_energy_fraction(const System& s, int nc) {
  const std::size_t cells = std::size_t(nc) * nc * nc;
  const Velocity c = mean_velocity(s);
  std::vector<double> sx(cells, 0.0), sy(cells, 0.0), sz(cells, 0.0), count(cells, 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    const std::size_t k = cell_of(s, i, nc);
    const double ux = s.p.vx[i] - c.x, uy = s.p.vy[i] - c.y, uz = s.p.vz[i] - c.z;
    sx[k] += ux; sy[k] += uy; sz[k] += uz; count[k] += 1.0;
    total += ux * ux + uy * uy + uz * uz;
  }
  double flow = 0.0;
  for (std::size_t k = 0; k < cells; ++k)
    if (count[k] > 0.0) flow += (sx[k] * sx[k] + sy[k] * sy[k] + sz[k] * sz[k]) / count[k];
  return flow / total;
}

double count_variance_ratio(const System& s, int nc) {
  std::vector<double> count(std::size_t(nc) * nc * nc, 0.0);
  for (std::size_t i = 0; i < s.n_grains; ++i) count[cell_of(s, i, nc)] += 1.0;
  const double mean = double(s.n_grains) / double(count.size());
  double var = 0.0;
  for (double c : count) var += (c - mean) * (c - mean);
  return var / double(count.size()) / mean;
}

}  // namespace granref
