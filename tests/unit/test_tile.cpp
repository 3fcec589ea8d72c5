// A tiled state (scene/tile.hpp) is the source repeated: every copy of a
// particle feels its original's force, so a tile of a packing at rest is at
// rest, and the extensive totals scale with the number of copies.
#include <catch2/catch.hpp>

#include <cmath>

#include "granref/engine/cell_list_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/scene/tile.hpp"
#include "support/scenes.hpp"

using namespace granref;

TEST_CASE("a tiled state repeats its source's forces in every copy", "[scene][tile]") {
  const Params P = test::small_cell(160);
  System s = test::prepared<CellListEngine>(P);
  {  // velocities and spins are copied with their particles
    System sw = s;
    test::stir(sw, 3, 4, 0.1, 0.2);
    const System tv = tile_system(sw, 2, 3);
    for (std::size_t c = 0; c < 6; ++c)
      for (std::size_t i = 0; i < s.n_grains; ++i) {
        REQUIRE(tv.p.vx[c * s.n_grains + i] == sw.p.vx[i]);
        REQUIRE(tv.p.vz[c * s.n_grains + i] == sw.p.vz[i]);
        REQUIRE(tv.p.wy[c * s.n_grains + i] == sw.p.wy[i]);
      }
    CHECK(tv.top.VX == s.top.VX);
  }
  for (std::size_t i = 0; i < s.p.size(); ++i) s.p.vx[i] = s.p.vy[i] = s.p.vz[i] = 0.0;
  s.top.VX = s.top.VZ = 0.0;
  const int nx = 2, ny = 3, copies = nx * ny;
  const Params T = tile_params(P, nx, ny);
  System t = tile_system(s, nx, ny);
  CHECK(T.scene.N == copies * P.scene.N);
  CHECK(T.scene.Lx == nx * P.scene.Lx);
  CHECK(T.scene.Ly == ny * P.scene.Ly);
  CHECK(T.scene.top_plate_mass == copies * P.scene.top_plate_mass);
  REQUIRE(t.p.size() == copies * s.p.size());
  REQUIRE(t.n_grains == copies * s.n_grains);
  REQUIRE(t.bottom_end - t.bottom_begin == copies * (s.bottom_end - s.bottom_begin));
  REQUIRE(t.top.end - t.top.begin == copies * (s.top.end - s.top.begin));
  CHECK(t.top.M == copies * s.top.M);
  CHECK(t.pressure_force == copies * s.pressure_force);

  CellListEngine es(engine_config_for(P)), et(engine_config_for(T));
  evaluate_forces(s, es);
  evaluate_forces(t, et);
  CHECK(t.last.n_contacts == copies * s.last.n_contacts);
  // A copy's separations differ from its original's by the rounding of
  // x + a Lx (|x| < 2 L here: a few ulp of 32, ~1e-14), so each contact force
  // by k_n times that, ~1e-11; a particle sums ~10 of them: 1e-9 with a margin,
  // far below the packing's forces (~1). (With the velocities zeroed above: a
  // pair at contact onset may touch in one and not the other, and with v_n != 0
  // the linear dashpot's force jumps there by eta v_n.)
  const double tol = 1e-9;
  auto check_range = [&](std::size_t s_begin, std::size_t s_end, std::size_t t_begin) {
    const std::size_t len = s_end - s_begin;
    for (int c = 0; c < copies; ++c)
      for (std::size_t k = 0; k < len; ++k) {
        const std::size_t i = s_begin + k, j = t_begin + std::size_t(c) * len + k;
        INFO("copy " << c << " of particle " << i);
        REQUIRE(std::abs(t.p.fx[j] - s.p.fx[i]) < tol);
        REQUIRE(std::abs(t.p.fy[j] - s.p.fy[i]) < tol);
        REQUIRE(std::abs(t.p.fz[j] - s.p.fz[i]) < tol);
        REQUIRE(t.p.body[j] == s.p.body[i]);
      }
  };
  check_range(0, s.n_grains, 0);
  check_range(s.bottom_begin, s.bottom_end, t.bottom_begin);
  check_range(s.top.begin, s.top.end, t.top.begin);
  CHECK(t.last.U_elastic == Approx(copies * s.last.U_elastic).epsilon(1e-9));
  // The rigid plate's contact force is the copies' sum: at rest it carries
  // the pressure, p Lx Ly, in the tile as in the source.
  CHECK(t.top.FZ + t.pressure_force == Approx(copies * (s.top.FZ + s.pressure_force)).epsilon(1e-9));
}

TEST_CASE("tiling refuses a state with contact histories", "[scene][tile]") {
  Params P = test::small_cell(160);
  P.contact.mu = 0.5;
  const System s = test::prepared<CellListEngine>(P);
  REQUIRE(!s.history.empty());  // a frictional packing at rest holds its shear springs
  CHECK_THROWS_WITH(tile_system(s, 2, 1), Catch::Contains("contact histories (friction) is not supported"));
}

TEST_CASE("tiling refuses fewer than one copy", "[scene][tile]") {
  const Params P = test::small_cell(40);
  const System s = build_stick_slip(P);
  CHECK_THROWS_AS(tile_system(s, 0, 1), std::invalid_argument);
  CHECK_THROWS_AS(tile_params(P, 1, 0), std::invalid_argument);
}
