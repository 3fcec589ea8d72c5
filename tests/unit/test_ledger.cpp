// The energy ledger: velocity Verlet's books close at second order with
// dashpots, friction, pressure and drive on; the residual is the scheme's own
// telescoping term and nothing else; the dissipation's parts by mechanism add
// up to it at first order; the drive's work is exact where it has a closed
// form. One body for both engines, with and without friction.
#include <catch2/catch.hpp>

#include <cmath>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/observe/ledger.hpp"
#include "support/engines.hpp"
#include "support/scenes.hpp"
#include "support/tolerances.hpp"

using namespace granref;

namespace {

// A prepared small cell, stirred: random grain velocities of rms `agitation`
// (and spins of rms 2 agitation / d) so that contacts keep forming, sliding
// and breaking during the test window.
System stirred_cell(const Params& P, double agitation) {
  System s = test::prepared<CellListEngine>(P);
  test::stir(s, 99, 5, agitation, P.contact.mu > 0 ? 2.0 * agitation : 0.0);
  return s;
}

// Velocity Verlet's kinetic energy differs from the trapezoid of the forces'
// work by a telescoping term: per degree of freedom of mass m,
//   K(t+dt) - K(t) = (F(t) + F(t+dt))/2 . (x(t+dt) - x(t)) + dt^2 (|F(t+dt)|^2 - |F(t)|^2) / (8 m)
// (from v(t+dt) - v(t) = (F(t) + F(t+dt)) dt / 2m). This is the scheme's
// dt^2 |F|^2 / (8m) summed over grains (m, and I for the spins) and the top plate (M).
double shadow_term(const System& s, double dt) {
  const Particles& p = s.p;
  double f2 = 0.0, t2 = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    f2 += p.fx[i] * p.fx[i] + p.fy[i] * p.fy[i] + p.fz[i] * p.fz[i];
    t2 += p.tx[i] * p.tx[i] + p.ty[i] * p.ty[i] + p.tz[i] * p.tz[i];
  }
  const double plate = s.top.present ? (s.top.FX * s.top.FX + s.top.FZ * s.top.FZ) / s.top.M : 0.0;
  return dt * dt / 8.0 * (f2 / s.m + t2 / sphere_inertia(s.m, s.contact.d) + plate);
}

struct Books {
  double worst_residual = 0.0;    // max over the run of |residual|
  double worst_unexplained = 0.0; // max of |residual - (shadow(t) - shadow(0))|
  double scale = 0.0;             // max of |E_total| terms, for round-off
  Ledger final;
};

// Runs s for time T at dt with engine E.
template <class E>
Books run_books(System s, const Params& P, double T, double dt) {
  E engine(engine_config_for(P));
  s.contact = contact_model_for(P);
  s.k_m = P.drive.k_m;
  s.V_d = P.drive.V_d;
  s.history.clear();
  evaluate_forces(s, engine);
  reset_ledger(s);
  const double shadow0 = shadow_term(s, dt);
  const StepConfig cfg{dt, P.integrate.max_overlap};
  const long long n = std::llround(T / dt);
  Books b;
  for (long long k = 0; k < n; ++k) {
    velocity_verlet_step(s, engine, cfg);
    const Ledger l = ledger(s);
    b.worst_residual = std::max(b.worst_residual, std::abs(l.residual));
    b.worst_unexplained = std::max(b.worst_unexplained, std::abs(l.residual - (shadow_term(s, dt) - shadow0)));
    b.scale = std::max({b.scale, std::abs(l.U_pressure), std::abs(l.E_total), l.D, l.W_drive});
  }
  b.final = ledger(s);
  return b;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("elastic contacts conserve energy at second order", "[ledger]", test::EngineTypes) {
  Params P = test::small_cell(160);
  const System s = stirred_cell(P, 0.2);
  P.contact.e = 1.0;  // no dashpot
  P.drive.k_m = 0.0;  // no drive spring (the pressure force is constant: conservative)
  P.drive.V_d = 0.0;
  const double T = 2.0;
  const double e1 = run_books<TestType>(s, P, T, 4e-3).worst_residual;
  const double e2 = run_books<TestType>(s, P, T, 2e-3).worst_residual;
  const double e3 = run_books<TestType>(s, P, T, 1e-3).worst_residual;
  INFO("max |residual|: " << e1 << ", " << e2 << ", " << e3);
  // Velocity Verlet is second order: the band is tests/support/tolerances.hpp's.
  CHECK(std::log2(e1 / e2) == Approx(2.0).margin(test::order_band));
  CHECK(std::log2(e2 / e3) == Approx(2.0).margin(test::order_band));
}

TEMPLATE_LIST_TEST_CASE("the books close at second order with dashpots, friction, pressure and drive", "[ledger]",
                        test::EngineTypes) {
  const double mu = GENERATE(0.0, 0.5);
  const double gamma_t = mu > 0 ? GENERATE(0.0, 10.0) : 0.0;  // the tangential dashpot too
  Params P = test::small_cell(160);
  P.contact.mu = mu;
  P.contact.gamma_t = gamma_t;
  P.drive.V_d = 0.05;
  const System s = stirred_cell(P, 0.2);
  const double T = 2.0;
  const Books b1 = run_books<TestType>(s, P, T, 2e-3);
  const Books b2 = run_books<TestType>(s, P, T, 1e-3);
  const Books b3 = run_books<TestType>(s, P, T, 5e-4);
  INFO("mu = " << mu << ", gamma_t = " << gamma_t << "; max |residual|: " << b1.worst_residual << ", " << b2.worst_residual << ", "
               << b3.worst_residual << "; unexplained " << b1.worst_unexplained << "; D " << b1.final.D
               << ", sliding part " << b1.final.D_slide);
  // The residual is the scheme's telescoping term and nothing else: what is
  // left is round-off, a few ulps of the largest ledger term per step summed
  // over the n steps (n eps scale, with a factor 10 for the terms per step).
  const double n3 = T / 5e-4;
  CHECK(b1.worst_unexplained <= 10.0 * n3 * test::eps * b1.scale);
  CHECK(b3.worst_unexplained <= 10.0 * n3 * test::eps * b3.scale);
  // Hence second order (band: tests/support/tolerances.hpp).
  CHECK(std::log2(b1.worst_residual / b2.worst_residual) == Approx(2.0).margin(test::order_band));
  CHECK(std::log2(b2.worst_residual / b3.worst_residual) == Approx(2.0).margin(test::order_band));
  // Something was dissipated, by every mechanism that is on.
  CHECK(b1.final.D > 0.0);
  CHECK(b1.final.D_n > 0.0);
  // With gamma_t = 0 the Coulomb cut only shortens xi; with gamma_t > 0 the
  // cut (LAMMPS' rule) also moves the dashpot's share into the spring, so only
  // the tangential sum D_t + D_slide is a dissipation (docs/model.md "Friction").
  if (mu > 0 && gamma_t == 0.0) CHECK(b1.final.D_slide > 0.0);
  if (mu > 0 && gamma_t > 0.0) {
    CHECK(b1.final.D_t > 0.0);
    CHECK(b1.final.D_t + b1.final.D_slide > 0.0);
  }
}

TEMPLATE_LIST_TEST_CASE("the dissipation's parts by mechanism add up to it at first order", "[ledger]",
                        test::EngineTypes) {
  const double mu = GENERATE(0.0, 0.5);
  Params P = test::small_cell(160);
  P.contact.mu = mu;
  // gamma_t = 0 (the default): the Coulomb cut only shortens xi.
  const System s = stirred_cell(P, 0.2);
  const double T = 1.0;
  // D_n, D_t, D_slide come from each evaluation's rates (the dashpots at the
  // half-step velocity: O(dt) per unit time, and the history's projection,
  // O(dt^2) per step, is in D only): their sum differs from D by O(dt).
  auto gap = [&](double dt) {
    const Ledger l = run_books<TestType>(s, P, T, dt).final;
    return std::abs(l.D - (l.D_n + l.D_t + l.D_slide));
  };
  const double g1 = gap(1e-3), g2 = gap(5e-4), g3 = gap(2.5e-4);
  INFO("mu = " << mu << "; |D - sum of parts|: " << g1 << ", " << g2 << ", " << g3);
  CHECK(std::log2(g1 / g2) == Approx(1.0).margin(test::order_band));
  CHECK(std::log2(g2 / g3) == Approx(1.0).margin(test::order_band));
}

TEST_CASE("the drive's work is exact with the plate held", "[ledger]") {
  // Spring end moving at V_d from the plate's position, plate not moving (no
  // grains, infinite mass in effect: its velocity is held at 0): the end's
  // work is int_0^T k_m (V_d t) V_d dt = k_m V_d^2 T^2 / 2 exactly, and the
  // trapezoid over each drift is exact for the linear integrand.
  Params P = test::small_cell(1);
  System s = build_stick_slip(P);
  s.n_grains = 0;  // the grain stays where it was built, untouched
  s.k_m = 2.0;
  s.V_d = 0.3;
  s.pressure_force = 0.0;
  s.top.M = 1e300;  // the spring's pull moves it by nothing
  s.X_end = s.top.X;  // no stretch at t = 0
  ReferenceEngine e(engine_config_for(P));
  evaluate_forces(s, e);
  reset_ledger(s);
  const double X0 = s.top.X;
  const StepConfig cfg{1e-2, P.integrate.max_overlap};
  const int n = 1000;
  for (int k = 0; k < n; ++k) {
    velocity_verlet_step(s, e, cfg);
  }
  REQUIRE(s.top.X == X0);
  const double T = n * cfg.dt;
  CHECK(s.W_drive == Approx(0.5 * 2.0 * 0.3 * 0.3 * T * T).epsilon(1e-12));
}
