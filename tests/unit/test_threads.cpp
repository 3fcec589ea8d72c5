// The cell-list engine's threaded force path gives bitwise the forces and
// totals of one thread, for any number of threads (deterministic reduction:
// each particle sums its pairs in ascending pair order, as the serial loop
// does), and so does a trajectory of many steps.
#include <catch2/catch.hpp>

#include "granref/engine/cell_list_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/checkpoint.hpp"
#include "support/bits.hpp"
#include "support/polydisperse.hpp"
#include "support/scenes.hpp"

using namespace granref;

using test::same_bits;

namespace {
// The laws every bitwise test runs over, each as a state to start from: the
// paper's frictionless and frictional cells (3000 steps), and with fewer
// steps (600) rolling resistance, Hertzian contacts with friction, and a
// gas of grains of their own sizes (ratio 1:2) with friction and rolling, and
// with Hertz-Mindlin from material constants (two materials).
struct LawCase {
  const char* name;
  Params P;        // the cell's parameters (the gas: its contact constants are the state's)
  bool gas;
  int steps;
};
std::vector<LawCase> law_cases() {
  std::vector<LawCase> cases;
  Params P = test::small_cell(160);
  cases.push_back({"hooke, frictionless", P, false, 3000});
  P.contact.mu = 0.5;
  cases.push_back({"hooke, friction", P, false, 3000});
  Params R = P;
  R.contact.rolling = "sds";
  R.contact.mu_r = 0.1;
  R.contact.gamma_r = 0.5;
  cases.push_back({"hooke, friction, rolling sds", R, false, 600});
  Params H = P;
  H.contact.normal = "hertz";
  cases.push_back({"hertz, friction", H, false, 600});
  cases.push_back({"own sizes 1:2, friction, rolling sds", P, true, 600});
  cases.push_back({"own sizes 1:2, hertz_material, mindlin", P, true, 600});
  return cases;
}
System gas_state(bool material) {
  test::PolydisperseSpec sp;
  sp.N = 300;
  sp.ratio = 2.0;
  sp.phi = 0.3;
  sp.mu = 0.5;
  sp.rolling = true;
  sp.w_rms = 1.0;
  sp.overlap = 0.05;  // contacts from the start
  sp.material = material;
  sp.rolling = !material;
  return test::polydisperse_gas(sp);
}

// Heats the grains (speeds ~0.3 along x and along `v2`, overlaps stay ~v/omega =
// 0.007 d) so that they travel beyond skin/2 and the lists are rebuilt.
void heat(System& s, std::vector<double>& v2) {
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    s.p.vx[i] += 0.3 * double(int((i * 37) % 11) - 5) / 5.0;
    v2[i] += 0.3 * double(int((i * 53) % 7) - 3) / 3.0;
  }
}

// A case's state to start from: the cell prepared (then driven `shear` steps
// so that contacts open and close and the dashpot works) and heated, so that
// the lists are rebuilt along the way; the gas as it is built (it moves).
System start_of(const LawCase& c, int shear) {
  if (c.gas) return gas_state(std::string(c.name).find("mindlin") != std::string::npos);
  System s = test::prepared<CellListEngine>(c.P);
  if (shear > 0) {
    CellListEngine e(engine_config_for(c.P));
    evaluate_forces(s, e);
    for (int k = 0; k < shear; ++k) velocity_verlet_step(s, e, StepConfig{c.P.integrate.dt, c.P.integrate.max_overlap});
  }
  heat(s, s.p.vz);
  return s;
}
}  // namespace

TEST_CASE("threaded cell-list forces are bitwise those of one thread", "[engine][threads]") {
  const LawCase lc = law_cases()[std::size_t(GENERATE(range(0, 6)))];  // every law: torques and histories too
  const Params& P = lc.P;
  const System base = start_of(lc, 2000);
  const bool friction = base.contact.friction();
  for (int threads : {2, 3, 4}) {
    System a = base, b = base;
    EngineConfig ca = engine_config_for(base, P.integrate), cb = ca;
    cb.threads = threads;
    CellListEngine ea(ca), eb(cb);
    ContactHistory ha, hb;
    const ForceSummary fa = ea.compute_forces(a.p, a.history, ha, P.integrate.dt);
    const ForceSummary fb = eb.compute_forces(b.p, b.history, hb, P.integrate.dt);
    INFO("threads = " << threads << ", " << lc.name);
    CHECK(same_bits(a.p.tx, b.p.tx));
    CHECK(same_bits(a.p.ty, b.p.ty));
    CHECK(same_bits(a.p.tz, b.p.tz));
    CHECK(ha.pair == hb.pair);
    CHECK(same_bits(ha.xi, hb.xi));
    CHECK(same_bits(ha.roll, hb.roll));
    CHECK(same_bits(fa.U_tangential, fb.U_tangential));
    CHECK(same_bits(fa.E_slide, fb.E_slide));
    CHECK(same_bits(fa.U_rolling, fb.U_rolling));
    CHECK(same_bits(fa.E_slide_rolling, fb.E_slide_rolling));
    CHECK(fa.n_sliding == fb.n_sliding);
    CHECK(fa.n_near_limit == fb.n_near_limit);
    if (friction) CHECK(ha.size() == fa.n_contacts);
    CHECK(same_bits(a.p.fx, b.p.fx));
    CHECK(same_bits(a.p.fy, b.p.fy));
    CHECK(same_bits(a.p.fz, b.p.fz));
    CHECK(same_bits(fa.U_elastic, fb.U_elastic));
    CHECK(same_bits(fa.P_dissipation, fb.P_dissipation));
    CHECK(same_bits(fa.max_overlap, fb.max_overlap));
    CHECK(fa.n_contacts == fb.n_contacts);
    CHECK(fa.n_contacts > 0);
    // And over the case's steps (list rebuilds included): the whole state, bit for bit.
    evaluate_forces(a, ea);
    evaluate_forces(b, eb);
    const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
    for (int k = 0; k < lc.steps; ++k) { velocity_verlet_step(a, ea, cfg); velocity_verlet_step(b, eb, cfg); }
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
  const LawCase lc = law_cases()[std::size_t(GENERATE(range(0, 6)))];
  const Params& P = lc.P;
  const System base = start_of(lc, 0);  // heated: the lists are rebuilt along the way
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  System a = base;
  EngineConfig ca = engine_config_for(base, P.integrate);
  ca.skin = 0.2;
  CellListEngine ea(ca);
  evaluate_forces(a, ea);
  for (int k = 0; k < lc.steps; ++k) velocity_verlet_step(a, ea, cfg);
  for (double skin : {0.01, 0.05, 0.5}) {
    System b = base;
    EngineConfig cb = ca;
    cb.skin = skin;
    CellListEngine eb(cb);
    evaluate_forces(b, eb);
    for (int k = 0; k < lc.steps; ++k) velocity_verlet_step(b, eb, cfg);
    INFO(lc.name << ", skin = " << skin << " against 0.2; list builds " << eb.n_builds() << " and " << ea.n_builds());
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
  const LawCase lc = law_cases()[std::size_t(GENERATE(range(0, 6)))];
  const Params& P = lc.P;
  const System base = start_of(lc, 0);  // contacts open, close and (with friction) slide; the lists are rebuilt
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  auto run = [&](bool use_avx2) {
    set_law_loop_avx2(use_avx2);
    System s = base;
    CellListEngine e(engine_config_for(base, P.integrate));
    evaluate_forces(s, e);
    std::size_t sliding = 0;
    for (int k = 0; k < lc.steps; ++k) {
      velocity_verlet_step(s, e, cfg);
      sliding += s.last.n_sliding;
    }
    return std::make_pair(s, sliding);
  };
  const auto [a, sliding_a] = run(true);
  const auto [b, sliding_b] = run(false);
  set_law_loop_avx2(avx2);
  INFO(lc.name);
  if (base.contact.friction()) CHECK(sliding_a > 0);  // the Coulomb step's both outcomes were taken
  CHECK(sliding_a == sliding_b);
  CHECK(first_difference(a, b).empty());
}
