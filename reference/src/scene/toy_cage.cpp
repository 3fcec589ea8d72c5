#include "granref/contact/dispatch.hpp"
#include "granref/scene/toy_cage.hpp"

#include <cmath>
#include <stdexcept>

#include "granref/core/random.hpp"

namespace granref {
namespace {
constexpr double kCentre = 3.0;  // in a 6 x 6 box: the cage's periodic images are > 2 d away
}

std::vector<std::array<double, 3>> toy_cage_sites(const ToyCageSpec& spec) {
  const double d = 1.0, c0 = kCentre;
  std::vector<std::array<double, 3>> sites;
  if (spec.dimension == 1) {
    const double W = d + 0.5 * spec.gap;
    sites = {{c0, c0, c0 - W}, {c0, c0, c0 + W}};
  } else {
    const double a = (d + spec.gap) / std::sqrt(2.0);
    for (int u = -1; u <= 1; u += 2)
      for (int v = -1; v <= 1; v += 2) {
        sites.push_back({c0 + u * a, c0 + v * a, c0});
        sites.push_back({c0 + u * a, c0, c0 + v * a});
        sites.push_back({c0, c0 + u * a, c0 + v * a});
      }
  }
  return sites;
}

System build(const ToyCageSpec& spec) {
  if (spec.dimension != 1 && spec.dimension != 3) throw std::invalid_argument("toy: dimension must be 1 or 3");
  if (!(spec.gap > 0) || !(spec.v0 > 0) || !(spec.e > 0 && spec.e <= 1) || !(spec.eps >= 0 && spec.eps <= 1))
    throw std::invalid_argument("toy: needs gap > 0, v0 > 0, e in (0, 1], eps in [0, 1]");
  if (spec.soft && spec.dimension != 3) throw std::invalid_argument("toy: a soft cage needs dimension 3");
  const double d = 1.0, m = 1.0, c0 = kCentre;
  System s;
  s.box = {2.0 * c0, 2.0 * c0};
  const Body cage = spec.soft ? Body::grain : Body::fixed;
  s.p.add(c0, c0, c0, Body::grain);  // the rattler, particle 0
  for (const auto& x : toy_cage_sites(spec)) s.p.add(x[0], x[1], x[2], cage);
  s.n_grains = spec.soft ? s.p.size() : 1;
  s.bottom_begin = s.n_grains;
  s.bottom_end = s.p.size();
  s.m = m;
  s.contact = contact::make_model(d, spec.k_n, spec.e, false, {1.0 / m, 0.0, 0.0});
  s.contact.with_power_dashpot(2.0 * spec.eps);
  s.contact.v_ref = spec.v0;
  Rng rng(spec.seed, rng_stream::toy_start);
  double ux = 0, uy = 0, uz = 1;
  if (spec.dimension == 3) {
    do { ux = rng.normal(); uy = rng.normal(); uz = rng.normal(); } while (ux * ux + uy * uy + uz * uz == 0.0);
    const double n = std::sqrt(ux * ux + uy * uy + uz * uz);
    ux /= n; uy /= n; uz /= n;
  }
  s.p.vx[0] = spec.v0 * ux; s.p.vy[0] = spec.v0 * uy; s.p.vz[0] = spec.v0 * uz;
  return s;
}

}  // namespace granref
