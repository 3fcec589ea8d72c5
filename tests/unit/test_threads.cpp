// The cell-list engine's threaded force path gives bitwise the forces and
// totals of one thread, for any number of threads (deterministic reduction:
// each particle sums its pairs in ascending pair order, as the serial loop
// does), and so does a trajectory of many steps.
#include <catch2/catch.hpp>

#include "granref/engine/cell_list_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/checkpoint.hpp"
#include "support/bits.hpp"
#include "support/scenes.hpp"

using namespace granref;

using test::same_bits;

namespace {
// Heats the grains (speeds ~0.3 along x and along `v2`, overlaps stay ~v/omega =
// 0.007 d) so that they travel beyond skin/2 and the lists are rebuilt.
void heat(System& s, std::vector<double>& v2) {
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    s.p.vx[i] += 0.3 * double(int((i * 37) % 11) - 5) / 5.0;
    v2[i] += 0.3 * double(int((i * 53) % 7) - 3) / 3.0;
  }
}
}  // namespace

TEST_CASE("threaded cell-list forces are bitwise those of one thread", "[engine][threads]") {
  Params P = test::small_cell(160);
  P.contact.mu = GENERATE(0.0, 0.5);  // with friction: torques and histories too
  System base = test::prepared<CellListEngine>(P);
  // Shear it a little so that contacts open and close and the dashpot works.
  {
    CellListEngine e(engine_config_for(P));
    evaluate_forces(base, e);
    for (int k = 0; k < 2000; ++k) velocity_verlet_step(base, e, StepConfig{P.integrate.dt, P.integrate.max_overlap});
  }
  // Then heat it: the list is rebuilt during the trajectory below.
  heat(base, base.p.vy);
  for (int threads : {2, 3, 4}) {
    System a = base, b = base;
    EngineConfig ca = engine_config_for(P), cb = ca;
    cb.threads = threads;
    CellListEngine ea(ca), eb(cb);
    ContactHistory ha, hb;
    const ForceSummary fa = ea.compute_forces(a.p, a.history, ha, P.integrate.dt);
    const ForceSummary fb = eb.compute_forces(b.p, b.history, hb, P.integrate.dt);
    INFO("threads = " << threads << ", mu = " << P.contact.mu);
    CHECK(same_bits(a.p.tx, b.p.tx));
    CHECK(same_bits(a.p.ty, b.p.ty));
    CHECK(same_bits(a.p.tz, b.p.tz));
    CHECK(ha.pair == hb.pair);
    CHECK(same_bits(ha.xi, hb.xi));
    CHECK(same_bits(fa.U_tangential, fb.U_tangential));
    CHECK(same_bits(fa.E_slide, fb.E_slide));
    CHECK(fa.n_sliding == fb.n_sliding);
    if (P.contact.mu > 0) CHECK(ha.size() == fa.n_contacts);
    CHECK(same_bits(a.p.fx, b.p.fx));
    CHECK(same_bits(a.p.fy, b.p.fy));
    CHECK(same_bits(a.p.fz, b.p.fz));
    CHECK(same_bits(fa.U_elastic, fb.U_elastic));
    CHECK(same_bits(fa.P_dissipation, fb.P_dissipation));
    CHECK(same_bits(fa.max_overlap, fb.max_overlap));
    CHECK(fa.n_contacts == fb.n_contacts);
    // And over 3000 steps (list rebuilds included): the whole state, bit for bit.
    evaluate_forces(a, ea);
    evaluate_forces(b, eb);
    const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
    for (int k = 0; k < 3000; ++k) { velocity_verlet_step(a, ea, cfg); velocity_verlet_step(b, eb, cfg); }
    CHECK(ea.n_builds() > 1);
    CHECK(first_difference(a, b).empty());
  }
}

TEST_CASE("the cell-list engine refuses fewer than one thread", "[engine][threads]") {
  EngineConfig c = engine_config_for(test::small_cell(10));
  c.threads = 0;
  CHECK_THROWS_WITH(CellListEngine(c), Catch::Contains("threads must be >= 1"));
}

// The skin decides which candidates the list holds and how often it is
// rebuilt, never the forces: pairs out of contact are skipped and the rest are
// summed in canonical (i, j) order. So a trajectory is bitwise the same for
// any skin, which is why the skin could be tuned for speed
// (docs/performance.md) without a campaign's identity or any result changing.
TEST_CASE("cell-list trajectories are bitwise independent of the skin", "[engine][skin]") {
  Params P = test::small_cell(160);
  P.contact.mu = GENERATE(0.0, 0.5);
  System base = test::prepared<CellListEngine>(P);
  heat(base, base.p.vz);  // the lists are rebuilt along the way
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  System a = base;
  EngineConfig ca = engine_config_for(P);
  ca.skin = 0.2;
  CellListEngine ea(ca);
  evaluate_forces(a, ea);
  for (int k = 0; k < 3000; ++k) velocity_verlet_step(a, ea, cfg);
  for (double skin : {0.01, 0.05, 0.5}) {
    System b = base;
    EngineConfig cb = ca;
    cb.skin = skin;
    CellListEngine eb(cb);
    evaluate_forces(b, eb);
    for (int k = 0; k < 3000; ++k) velocity_verlet_step(b, eb, cfg);
    INFO("mu = " << P.contact.mu << ", skin = " << skin << " against 0.2; list builds " << eb.n_builds() << " and " << ea.n_builds());
    CHECK(eb.n_builds() != ea.n_builds());  // the lists really differed in life
    CHECK(first_difference(a, b).empty());
  }
}

// The serial loops' law and scatter steps (frictional and frictionless) run
// in AVX2 where the CPU has it, else in baseline x86-64 (SSE2): the same IEEE
// operations per contact at another width, so a trajectory is bitwise the
// same whichever runs.
TEST_CASE("the serial law loops give the same bits in AVX2 and in baseline x86-64", "[engine][simd]") {
  const bool avx2 = law_loop_avx2();
  if (!avx2) {
    WARN("this CPU has no AVX2: only the baseline build runs here");
    CHECK_THROWS_WITH(set_law_loop_avx2(true), Catch::Contains("no AVX2"));
    return;
  }
  Params P = test::small_cell(160);
  P.contact.mu = GENERATE(0.5, 0.0);
  System base = test::prepared<CellListEngine>(P);
  heat(base, base.p.vz);  // contacts open, close and (with friction) slide; the lists are rebuilt
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  auto run = [&](bool use_avx2) {
    set_law_loop_avx2(use_avx2);
    System s = base;
    CellListEngine e(engine_config_for(P));
    evaluate_forces(s, e);
    std::size_t sliding = 0;
    for (int k = 0; k < 3000; ++k) {
      velocity_verlet_step(s, e, cfg);
      sliding += s.last.n_sliding;
    }
    return std::make_pair(s, sliding);
  };
  const auto [a, sliding_a] = run(true);
  const auto [b, sliding_b] = run(false);
  set_law_loop_avx2(avx2);
  INFO("mu = " << P.contact.mu);
  if (P.contact.mu > 0) CHECK(sliding_a > 0);  // the Coulomb step's both outcomes were taken
  CHECK(sliding_a == sliding_b);
  CHECK(first_difference(a, b).empty());
}
