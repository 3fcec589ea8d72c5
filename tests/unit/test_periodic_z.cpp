// A box periodic in z (the homogeneous cooling scene): both engines see
// contacts across the z faces as across any other, and the cooling gas's
// builder gives what it promises.
#include <catch2/catch.hpp>

#include <cmath>

#include "granref/contact/dispatch.hpp"
#include "granref/engine/cell_list_engine.hpp"
#include "granref/engine/reference_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/scene/binary_collision.hpp"
#include "granref/scene/cooling.hpp"
#include "support/engines.hpp"

using namespace granref;

namespace {
// Two grains approaching head-on along z, centred at z = zc (unwrapped
// positions), in a box periodic in z of length 12.
System pair_along_z(double zc) {
  BinaryCollisionSpec spec;
  spec.direction = {0.0, 0.0, 1.0};
  spec.speed = 0.5;
  spec.gap = 0.013;
  System s = binary_collision(spec);
  s.box = Box{12.0, 12.0, 12.0};
  const double shift = zc - 0.5 * (s.p.z[0] + s.p.z[1]);
  for (int k = 0; k < 2; ++k) s.p.z[k] += shift;
  return s;
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("a collision across the periodic z face is the interior one", "[periodic_z]", test::EngineTypes) {
  // The pair centred on the face z = 0 (one grain at z < 0, one at z > 0, and
  // a copy of that with the upper grain moved up by Lz: the images meet across
  // the face) against the same pair centred at z = 6, inside the box. The
  // minimum image makes the three separations equal up to the rounding of
  // z +- Lz (a few ulps of 12), so the velocities after agree to round-off
  // amplified over the contact (1e-12 relative, as the engines' agreement).
  System inside = pair_along_z(6.0), face = pair_along_z(0.0), wrapped = pair_along_z(0.0);
  wrapped.p.z[0] += 12.0;  // the lower grain's image above the box
  auto run = [](System& s) {
    TestType engine(EngineConfig{s.box, s.contact});
    const StepConfig cfg{5e-3, 0.5};
    evaluate_forces(s, engine);
    int contact_steps = 0;
    for (int k = 0; k < 200; ++k) {
      velocity_verlet_step(s, engine, cfg);
      contact_steps += s.last.n_contacts > 0;
    }
    return contact_steps;
  };
  const int n_inside = run(inside), n_face = run(face), n_wrapped = run(wrapped);
  REQUIRE(n_inside > 5);  // they collided
  CHECK(n_face == n_inside);
  CHECK(n_wrapped == n_inside);
  for (int k = 0; k < 2; ++k) {
    CHECK(face.p.vz[k] == Approx(inside.p.vz[k]).epsilon(1e-12));
    CHECK(wrapped.p.vz[k] == Approx(inside.p.vz[k]).epsilon(1e-12));
  }
  CHECK(inside.p.vz[0] < 0.0);  // rebounded
}

TEST_CASE("the cell list refuses a periodic z shorter than two list radii", "[periodic_z]") {
  const auto table = contact::make_model(1.0, 1000.0, 0.88, false, {1.0, 0.0, 0.0});
  CHECK_THROWS_WITH(CellListEngine(EngineConfig{Box{8.0, 8.0, 2.0}, table, 0.1}),
                    Catch::Contains("Lx, Ly and Lz must exceed 2 (d + skin)"));
  // The bound itself: 2 (d + skin) = 2 (1 + 0.1) is the double 2.2, refused;
  // the next double above it is accepted.
  CHECK_THROWS_WITH(CellListEngine(EngineConfig{Box{8.0, 8.0, 2.2}, table, 0.1}),
                    Catch::Contains("Lx, Ly and Lz must exceed 2 (d + skin)"));
  const CellListEngine just_above(EngineConfig{Box{8.0, 8.0, std::nextafter(2.2, 3.0)}, table, 0.1});
  CHECK(just_above.name() == std::string("cell_list"));
}

TEST_CASE("the cooling gas: no overlaps, no momentum, the temperature asked for", "[periodic_z]") {
  CoolingSpec spec;
  spec.N = 400;
  spec.phi = 0.2;
  spec.T0 = 0.3;
  const System s = cooling_gas(spec);
  REQUIRE(s.p.size() == 400u);
  CHECK(s.box.periodic_z());
  CHECK(400 * M_PI / 6.0 / (s.box.Lx * s.box.Ly * s.box.Lz) == Approx(0.2).epsilon(1e-12));
  double px = 0.0, py = 0.0, pz = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i) { px += s.p.vx[i]; py += s.p.vy[i]; pz += s.p.vz[i]; }
  CHECK(std::abs(px) + std::abs(py) + std::abs(pz) < 1e-12);
  CHECK(granular_temperature(s) == Approx(0.3).epsilon(1e-12));
  ReferenceEngine engine(EngineConfig{s.box, s.contact});
  CHECK(engine.contact_pairs(s.p).empty());  // random sequential addition: no overlaps, across faces included
  CHECK_THROWS_WITH(cooling_gas([] { CoolingSpec b; b.phi = 0.4; return b; }()), Catch::Contains("phi must be in (0, 0.3]"));
  CHECK_THROWS_WITH(cooling_gas([] { CoolingSpec b; b.N = 1; return b; }()), Catch::Contains("N must be >= 2"));
  CHECK_THROWS_WITH(cooling_gas([] { CoolingSpec b; b.T0 = 0.0; return b; }()), Catch::Contains("T0 must be > 0"));
}

TEST_CASE("the flow energy fraction tells a vortex from a gas", "[periodic_z]") {
  // Independent velocities: about n^3 / N. A shear flow v_x = sin(2 pi z / L):
  // the coarse-grained field carries almost all of it.
  CoolingSpec spec;
  spec.N = 2000;
  System s = cooling_gas(spec);
  const double gas = flow_energy_fraction(s, 4) * spec.N / 64.0;
  CHECK(gas > 0.6);
  CHECK(gas < 1.4);  // 1 +- 0.1 (a sum of 64 chi-square(3) terms), with room
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    s.p.vx[i] = std::sin(2.0 * M_PI * s.p.z[i] / s.box.Lz);
    s.p.vy[i] = s.p.vz[i] = 0.0;
  }
  CHECK(flow_energy_fraction(s, 4) > 0.7);
}
