// The cell list's grid is capped at 8 n + 27 cells for n particles
// (CellListEngine::cell_grid), so that a sparse scene's list rebuild costs
// O(n). The cap may change only what a rebuild costs: cells stay at least
// r_list wide, and a capped grid gives bitwise the forces, torques, histories
// and candidate pairs of the uncapped one, and the same trajectory.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <array>

#include "granref/contact/dispatch.hpp"
#include "granref/engine/cell_list_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/scene/binary_collision.hpp"
#include "support/bits.hpp"
#include "support/generators.hpp"

using namespace granref;
using test::in;
using test::same_bits;

namespace {
std::size_t cells(const std::array<int, 3>& g) { return std::size_t(g[0]) * std::size_t(g[1]) * std::size_t(g[2]); }
}  // namespace

TEST_CASE("the capped cell grid keeps cells at least r_list wide and at most 8 n + 27 of them", "[engine][cells]") {
  rc::prop("random boxes, lists and particle counts", [] {
    Box box{*in(2.6, 300.0), *in(2.6, 300.0)};
    const bool periodic_z = *rc::gen::arbitrary<bool>();
    if (periodic_z) box.Lz = *in(2.6, 300.0);
    const double r_list = *in(0.5, 0.999) * 0.5 * std::min({box.Lx, box.Ly, periodic_z ? box.Lz : 1e300});
    const double zspan = periodic_z ? box.Lz : *in(0.0, 300.0);
    const std::size_t n = std::size_t(*rc::gen::inRange(1, 20000));
    const auto fine = CellListEngine::cell_grid(box, r_list, zspan, n, CellCap::none);
    const auto capped = CellListEngine::cell_grid(box, r_list, zspan, n, CellCap::by_particles);
    const std::size_t max_cells = 8 * n + 27;
    RC_ASSERT(cells(capped) <= max_cells);
    // never finer than the uncapped grid, whose cells are the narrowest allowed (>= r_list)
    for (int a = 0; a < 3; ++a) RC_ASSERT(capped[std::size_t(a)] >= 1 && capped[std::size_t(a)] <= fine[std::size_t(a)]);
    RC_ASSERT(box.Lx / capped[0] >= r_list);
    RC_ASSERT(box.Ly / capped[1] >= r_list);
    if (periodic_z) RC_ASSERT(box.Lz / capped[2] >= r_list);
    if (cells(fine) <= max_cells) {
      RC_ASSERT(capped == fine);  // dense scenes (the paper's) are untouched
    } else {
      // Not coarser than needed: the last halving took an axis a >= 2 to
      // floor(a / 2) >= a / 3, from more than max_cells cells.
      RC_ASSERT(3 * cells(capped) > max_cells);
    }
  });
}

TEST_CASE("a capped cell grid gives the uncapped one's forces bit for bit", "[engine][cells]") {
  rc::prop("sparse random particles with friction and histories", [] {
    Box box{*in(12.0, 60.0), *in(12.0, 60.0)};
    const bool periodic_z = *rc::gen::inRange(0, 3) == 0;
    if (periodic_z) box.Lz = *in(12.0, 60.0);
    const double skin = *in(0.01, 1.0);
    auto table = contact::make_model(1.0, 1000.0, 0.88, false, {1.0, 0.0, 0.01});
    table.with_friction(*rc::gen::element(0.0, 0.5), 2.0 / 7.0, 0.0);
    Particles p;
    const int n = *rc::gen::inRange(2, 40);
    const double height = periodic_z ? box.Lz : *in(1.0, 30.0);
    for (int i = 0; i < n; ++i) {
      const int kind = *rc::gen::inRange(0, 6);
      double x = *in(0.0, box.Lx), y = *in(0.0, box.Ly), z = *in(0.0, height);
      if (kind == 1) x = *in(-0.3, 0.3);  // across the periodic face
      if (kind == 2 && i > 0) { x = p.x.back() + 0.99; y = p.y.back(); z = p.z.back(); }  // in contact
      p.add(x, y, z, kind == 3 ? Body::fixed : Body::grain);
      p.vx.back() = *in(-1, 1); p.vy.back() = *in(-1, 1); p.vz.back() = *in(-1, 1);
      if (p.body.back() == Body::grain) { p.wx.back() = *in(-2, 2); p.wy.back() = *in(-2, 2); }
    }
    const EngineConfig cfg{box, table, skin};
    CellListEngine capped(cfg, CellCap::by_particles), fine(cfg, CellCap::none);
    Particles a = p, b = p;
    // A history for some pairs (in contact or not): both must keep those in contact alike.
    ContactHistory history, next_a, next_b;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (*rc::gen::inRange(0, 3) == 0)
          history.push_back(pair_key(std::uint32_t(i), std::uint32_t(j)), *in(-0.02, 0.02), *in(-0.02, 0.02), *in(-0.02, 0.02));
    const ForceSummary sa = capped.compute_forces(a, history, next_a, 5e-3);
    const ForceSummary sb = fine.compute_forces(b, history, next_b, 5e-3);
    RC_TAG(capped.grid() == fine.grid() ? "cap not binding" : "cap binding");
    RC_ASSERT(cells(capped.grid()) <= 8 * std::size_t(n) + 27);
    RC_ASSERT(capped.n_candidates() == fine.n_candidates());
    RC_ASSERT(sa.n_contacts == sb.n_contacts);
    RC_ASSERT(capped.contact_pairs(a) == fine.contact_pairs(b));
    for (auto v : {&Particles::fx, &Particles::fy, &Particles::fz, &Particles::tx, &Particles::ty, &Particles::tz})
      RC_ASSERT(same_bits(a.*v, b.*v));
    RC_ASSERT(next_a.pair == next_b.pair);
    RC_ASSERT(same_bits(next_a.xi, next_b.xi));
  });
}

TEST_CASE("an oblique frictional impact in a wide box is the same trajectory on a capped grid", "[engine][cells]") {
  // The restitution tests' scene: two spheres in a 40 x 40 box, 38 x 38 cells
  // uncapped for 2 particles; capped at 8 * 2 + 27 = 43.
  BinaryCollisionSpec spec;
  spec.mu = 0.5;
  spec.against_plate = GENERATE(false, true);
  spec.direction = {0.6, 0.0, 0.8};
  spec.gap = 0.3;
  spec.v_extra = {0.0, 0.7, 0.0};
  spec.w0 = {0.0, 0.0, 3.0};
  System a = binary_collision(spec), b = a;
  const EngineConfig cfg{a.box, a.contact, 0.05};
  CellListEngine capped(cfg, CellCap::by_particles), fine(cfg, CellCap::none);
  const StepConfig step{5e-3, 0.5};
  evaluate_forces(a, capped);
  evaluate_forces(b, fine);
  for (int k = 0; k < 400; ++k) {
    velocity_verlet_step(a, capped, step);
    velocity_verlet_step(b, fine, step);
  }
  INFO("grids " << capped.grid()[0] << "x" << capped.grid()[1] << "x" << capped.grid()[2] << " and " << fine.grid()[0]
                << "x" << fine.grid()[1] << "x" << fine.grid()[2] << "; builds " << capped.n_builds());
  CHECK(cells(capped.grid()) <= 43);
  CHECK(cells(fine.grid()) > 43);   // the cap binds here
  CHECK(capped.n_builds() > 1);     // and the lists were rebuilt on the way
  CHECK(capped.n_builds() == fine.n_builds());
  CHECK(first_difference(a, b).empty());
}
