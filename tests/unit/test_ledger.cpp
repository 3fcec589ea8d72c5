// The energy ledger: conservation at second order for elastic contacts, and
// closure at the scheme's (first) order with dashpots, pressure and drive on.
// One body for both engines.
#include <catch2/catch.hpp>

#include <cmath>

#include "granref/core/random.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/observe/ledger.hpp"
#include "support/engines.hpp"
#include "support/scenes.hpp"
#include "support/tolerances.hpp"

using namespace granref;

namespace {

// A prepared small cell, stirred: random grain velocities of rms `agitation`
// so that contacts keep forming and breaking during the test window.
System stirred_cell(const Params& P, double agitation) {
  System s = test::prepared<CellListEngine>(P);
  Rng rng(99, 5);
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    s.p.vx[i] = agitation * rng.normal();
    s.p.vy[i] = agitation * rng.normal();
    s.p.vz[i] = agitation * rng.normal();
  }
  return s;
}

// Runs s for time T at dt with engine E; returns max |residual| (or the final one).
template <class E>
double residual_after(System s, const Params& P, double T, double dt, bool max_over_run) {
  E engine(engine_config_for(P));
  s.contact = contact_table_for(P);
  s.k_m = P.drive.k_m;
  s.V_d = P.drive.V_d;
  evaluate_forces(s, engine);
  reset_ledger(s);
  const StepConfig cfg{dt, P.integrate.max_overlap};
  const long long n = std::llround(T / dt);
  double worst = 0.0;
  for (long long k = 0; k < n; ++k) {
    velocity_verlet_step(s, engine, cfg);
    worst = std::max(worst, std::abs(ledger(s).residual));
  }
  return max_over_run ? worst : std::abs(ledger(s).residual);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("elastic contacts conserve energy at second order", "[ledger]", test::EngineTypes) {
  Params P = test::small_cell(160);
  const System s = stirred_cell(P, 0.2);
  P.contact.e = 1.0;  // no dashpot
  P.drive.k_m = 0.0;  // no drive spring (the pressure force is constant: conservative)
  P.drive.V_d = 0.0;
  const double T = 2.0;
  const double e1 = residual_after<TestType>(s, P, T, 4e-3, true);
  const double e2 = residual_after<TestType>(s, P, T, 2e-3, true);
  const double e3 = residual_after<TestType>(s, P, T, 1e-3, true);
  INFO("max |residual|: " << e1 << ", " << e2 << ", " << e3);
  // Velocity Verlet is second order: the band is tests/support/tolerances.hpp's.
  CHECK(std::log2(e1 / e2) == Approx(2.0).margin(test::order_band));
  CHECK(std::log2(e2 / e3) == Approx(2.0).margin(test::order_band));
}

TEMPLATE_LIST_TEST_CASE("ledger closes at first order with dashpots, pressure and drive", "[ledger]",
                        test::EngineTypes) {
  Params P = test::small_cell(160);
  P.drive.V_d = 0.05;
  const System s = stirred_cell(P, 0.2);
  const double T = 2.0;
  // dt from t_c/70 down, where the first-order term dominates (at the paper's
  // dt = t_c/14 the O(dt^2) remainder still bends the measured order to ~0.7).
  const double e1 = residual_after<TestType>(s, P, T, 1e-3, false);
  const double e2 = residual_after<TestType>(s, P, T, 5e-4, false);
  const double e3 = residual_after<TestType>(s, P, T, 2.5e-4, false);
  INFO("final |residual|: " << e1 << ", " << e2 << ", " << e3);
  // The dashpot uses the half-step velocity: the scheme is first order here.
  CHECK(std::log2(e1 / e2) == Approx(1.0).margin(test::order_band));
  CHECK(std::log2(e2 / e3) == Approx(1.0).margin(test::order_band));
}
