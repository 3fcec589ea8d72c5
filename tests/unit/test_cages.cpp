// The cage of a rattler (observe/cages.hpp) against an independent estimate:
// a grain in an octahedral cage of six fixed spheres, and a lone grain.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "granref/observe/cages.hpp"

using namespace granref;

namespace {
// A grain at the origin, six obstacle grains at distance L along +-x, +-y, +-z.
System octahedral_cage(double L) {
  System s;
  s.box = {20.0, 20.0};
  s.p.add(0, 0, 0, Body::grain);
  const double at[6][3] = {{L, 0, 0}, {-L, 0, 0}, {0, L, 0}, {0, -L, 0}, {0, 0, L}, {0, 0, -L}};
  for (const auto& a : at) s.p.add(a[0], a[1], a[2], Body::grain);
  s.n_grains = 7;
  return s;
}
}  // namespace

TEST_CASE("a rattler's free volume agrees with a Monte Carlo estimate of its cage", "[cages]") {
  const double g = GENERATE(0.02, 0.05);  // gap: the centre moves ~ +-g along each axis
  INFO("gap " << g);
  const System s = octahedral_cage(1.0 + g);
  const std::vector<int> is_rattler = {1, 0, 0, 0, 0, 0, 0};
  const Cage c = cage_of(s, 0, is_rattler);
  REQUIRE(!c.open);
  // Independent estimate: uniform points in the cube |x_i| <= b, free if at
  // distance >= d from every obstacle. The cage is the neighbourhood of the
  // origin bounded by the six spheres; it reaches g along the axes and
  // ~1.06 g along the diagonals (solving (L - c)^2 + 2 c^2 = 1), so b = 1.5 g
  // holds it whole, and no point of the cube is free outside it (the three
  // exclusion spheres of each octant overlap beyond it).
  const double b = 1.5 * g;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-b, b);
  const long long n = 400000;
  long long in = 0;
  for (long long k = 0; k < n; ++k) {
    const double x = u(rng), y = u(rng), z = u(rng);
    bool free = true;
    for (std::size_t j = 1; j < 7 && free; ++j) {
      const double dx = x - s.p.x[j], dy = y - s.p.y[j], dz = z - s.p.z[j];
      free = dx * dx + dy * dy + dz * dz >= 1.0;
    }
    in += free;
  }
  const double p = double(in) / double(n), box = std::pow(2 * b, 3);
  const double v_mc = p * box, sigma_mc = std::sqrt(p * (1 - p) / double(n)) * box;
  INFO("grid " << c.free_volume << " (h " << c.h << ", rel. error " << c.rel_error << "), Monte Carlo " << v_mc
               << " +- " << sigma_mc);
  // The grid count is first order in h, so its error is about its change at
  // the last halving (Richardson: v(h) - v_exact ~ v(2h) - v(h)); allow twice
  // that, and 4 standard errors of the Monte Carlo estimate.
  CHECK(std::abs(c.free_volume - v_mc) <= 2 * c.rel_error * c.free_volume + 4 * sigma_mc);
  CHECK(c.rel_error < 0.05);  // the refinement did converge
  CHECK(c.free_volume > std::pow(2 * g, 3));  // the faces bulge out: more than the cube of side 2 g
}

TEST_CASE("a grain with no cage around it is reported open", "[cages]") {
  System s = octahedral_cage(1.05);
  const std::vector<int> everyone_rattles = {1, 1, 1, 1, 1, 1, 1};  // rattlers are not obstacles
  CHECK(cage_of(s, 0, everyone_rattles).open);
  std::vector<int> one_face_missing = {1, 0, 0, 0, 0, 0, 1};  // -z obstacle gone: the cage opens downwards
  CHECK(cage_of(s, 0, one_face_missing).open);
}
