// Plates are tight: statically (the covering proof of scene/plate.hpp) and
// dynamically (no grain ever leaves the gap during a driven run).
#include <catch2/catch.hpp>

#include <algorithm>

#include "granref/engine/cell_list_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/scene/plate.hpp"
#include "support/scenes.hpp"

using namespace granref;

TEST_CASE("generated plates cover the plane: no grain can pass", "[plates]") {
  // Each plate costs ~0.1 s to generate: a fixed sample of seeds rather than
  // RapidCheck's hundred cases.
  for (std::uint64_t seed : {1u, 2u, 3u, 17u, 12345u, 999999u})
    for (double roughness : {0.0, 0.25, 0.5}) {
      PlateSpec spec;
      spec.seed = seed;
      spec.roughness = roughness;
      const PlateLayout plate = make_tight_plate(spec);
      CHECK(plate.x.size() == 100u);
      CHECK(plate_covering_margin(plate, spec) >= 0.0);
      for (double s : plate.s) CHECK((s >= 0.0 && s <= roughness));
    }
}

TEST_CASE("a plate with a hole fails the covering check", "[plates]") {
  PlateSpec spec;
  PlateLayout plate = make_tight_plate(spec);
  // Remove every grain within 1.2 d of one point: a hole a grain can pass.
  PlateLayout holed;
  for (std::size_t k = 0; k < plate.x.size(); ++k)
    if (std::hypot(plate.x[k] - 10.0, plate.y[k] - 2.5) > 1.2) {
      holed.x.push_back(plate.x[k]); holed.y.push_back(plate.y[k]); holed.s.push_back(plate.s[k]);
    }
  CHECK(plate_covering_margin(holed, spec) < 0.0);
  spec.density = 0.5;
  CHECK_THROWS_AS(make_tight_plate(spec), std::invalid_argument);
}

namespace {
bool all_grains_between_plates(const System& s) {
  double z_lo = 1e300, z_hi = -1e300;
  for (std::size_t i = s.bottom_begin; i < s.bottom_end; ++i) z_lo = std::min(z_lo, s.p.z[i]);
  for (std::size_t i = s.top.begin; i < s.top.end; ++i) z_hi = std::max(z_hi, s.p.z[i]);
  for (std::size_t i = 0; i < s.n_grains; ++i)
    if (!(s.p.z[i] > z_lo && s.p.z[i] < z_hi)) return false;
  return true;
}

void drive_and_check(const Params& P, long long n_steps) {
  System s = test::prepared<CellListEngine>(P);
  CellListEngine engine(engine_config_for(P));
  evaluate_forces(s, engine);
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  double x0 = s.top.X;
  for (long long k = 0; k < n_steps; ++k) {
    velocity_verlet_step(s, engine, cfg);
    if (k % 10 == 0) REQUIRE(all_grains_between_plates(s));
  }
  INFO("top plate moved " << s.top.X - x0 << " d");
  CHECK(s.top.X - x0 > 1.0);  // the plate did slide: grains were sheared against both plates
}
}  // namespace

TEST_CASE("no grain leaves the gap during a driven run", "[plates]") {
  Params P = test::small_cell(160);
  P.contact.mu = GENERATE(0.0, 0.5);
  P.drive.V_d = 0.1;  // fast drive: the plate slides several d within the window
  // With friction the pile holds until the spring carries ~0.4 p Lx Ly = 13
  // (docs/validation.md), i.e. until its end has moved ~13 d: twice the steps.
  drive_and_check(P, P.contact.mu > 0 ? 40000 : 20000);
}

TEST_CASE("no grain leaves the gap during a long driven run of the paper's scene", "[plates][slow]") {
  Params P;
  P.drive.V_d = 0.05;
  drive_and_check(P, 400000);
}
