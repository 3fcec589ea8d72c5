// The contact law and its analytic companions, checked on their own:
// formulas against a high-accuracy ODE solution of one isolated collision.
#include <boost/numeric/odeint.hpp>
#include <catch2/catch.hpp>
#include <cmath>

#include "granref/contact/dispatch.hpp"
#include "granref/contact/spring_dashpot.hpp"

using namespace granref;
using namespace granref::contact;

namespace {
// Integrates m_eff delta'' = -f_n(delta, v_n) through one collision with
// dopri5 at tolerance 1e-12 and returns the rebound/approach speed ratio.
double ode_restitution(double k_n, double eta, double m_eff, bool clamp) {
  using state = std::array<double, 2>;  // delta, d(delta)/dt = -v_n
  state y{{0.0, 1.0}};
  auto rhs = [&](const state& s, state& dsdt, double) {
    const auto c = spring_dashpot(s[0], -s[1], k_n, eta, clamp);
    dsdt[0] = s[1];
    dsdt[1] = -c.f_n / m_eff;
  };
  namespace ode = boost::numeric::odeint;
  auto stepper = ode::make_dense_output(1e-13, 1e-13, ode::runge_kutta_dopri5<state>());
  stepper.initialize(y, 0.0, 1e-5);
  // Advance until delta returns to 0 (or the clamped force vanishes), then bisect the crossing.
  auto ended = [&](const state& s) { return s[0] <= 0.0 || (clamp && k_n * s[0] + eta * s[1] <= 0.0); };
  while (true) {
    stepper.do_step(rhs);
    if (stepper.current_time() > 1e-3 && ended(stepper.current_state())) break;
  }
  double lo = stepper.previous_time(), hi = stepper.current_time();
  state s;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    stepper.calc_state(mid, s);
    (ended(s) ? hi : lo) = mid;
  }
  stepper.calc_state(hi, s);
  return -s[1] / 1.0;
}
}  // namespace

TEST_CASE("eta from e and m_eff reproduces restitution e analytically", "[contact]") {
  for (double e : {0.1, 0.5, 0.88, 0.99}) {
    for (double m_eff : {0.5, 1.0, 100.0 / 101.0}) {
      const double eta = eta_for(e, m_eff, 1000.0);
      CHECK(restitution(1000.0, eta, m_eff) == Approx(e).epsilon(1e-14));
    }
  }
  CHECK(eta_for(1.0, 0.5, 1000.0) == 0.0);
}

TEST_CASE("analytic restitution and contact time match an accurate ODE solution", "[contact]") {
  const double k_n = 1000.0;
  for (double e : {0.5, 0.88}) {
    for (double m_eff : {0.5, 1.0}) {
      const double eta = eta_for(e, m_eff, k_n);
      // dopri5 at 1e-13 local tolerance: the crossing is found to ~1e-12.
      CHECK(ode_restitution(k_n, eta, m_eff, false) == Approx(restitution(k_n, eta, m_eff)).epsilon(1e-9));
      CHECK(ode_restitution(k_n, eta, m_eff, true) == Approx(restitution_clamped(k_n, eta, m_eff)).epsilon(1e-9));
    }
  }
  // docs/model.md: clamping a target of 0.88 gives 0.8829 (to the 4 digits quoted there).
  const double eta = eta_for(0.88, 0.5, k_n);
  CHECK(restitution_clamped(k_n, eta, 0.5) == Approx(0.8829).margin(5e-5));
  // Contact time for grain-grain: ~0.07 (docs/model.md), i.e. ~14 steps of dt = 5e-3.
  CHECK(contact_time(k_n, eta, 0.5) == Approx(M_PI / std::sqrt(2000.0 - std::pow(eta, 2))).epsilon(1e-15));
  CHECK(contact_time(k_n, eta, 0.5) == Approx(0.0703).margin(5e-4));
}

TEST_CASE("spring-dashpot signs and clamping", "[contact]") {
  // Approaching (v_n < 0): dashpot adds repulsion and dissipates eta v_n^2.
  auto c = spring_dashpot(0.01, -1.0, 1000.0, 2.0, false);
  CHECK(c.f_n == Approx(12.0));
  CHECK(c.U == Approx(0.05));
  CHECK(c.P == Approx(2.0));
  // Separating fast: unclamped force turns attractive; clamped it is 0 and
  // the dissipation is the elastic power k_n delta v_n.
  c = spring_dashpot(0.001, 2.0, 1000.0, 2.0, false);
  CHECK(c.f_n == Approx(-3.0));
  c = spring_dashpot(0.001, 2.0, 1000.0, 2.0, true);
  CHECK(c.f_n == 0.0);
  CHECK(c.P == Approx(2.0));
}

TEST_CASE("contact table: reduced masses and who interacts", "[contact]") {
  const double M = 100.0;
  const auto t = make_model(1.0, 1000.0, 0.88, false, {1.0, 0.0, 1.0 / M});
  CHECK(t.m_eff_of(Body::grain, Body::grain) == Approx(0.5));
  CHECK(t.m_eff_of(Body::grain, Body::fixed) == Approx(1.0));
  CHECK(t.m_eff_of(Body::grain, Body::top_plate) == Approx(M / (1.0 + M)));
  CHECK(t.m_eff_of(Body::fixed, Body::top_plate) == Approx(M));
  CHECK(t.interacts_of(Body::grain, Body::grain));
  CHECK_FALSE(t.interacts_of(Body::fixed, Body::fixed));
  CHECK_FALSE(t.interacts_of(Body::top_plate, Body::top_plate));
  CHECK(t.interacts_of(Body::fixed, Body::top_plate));
  CHECK(t.eta_of(Body::grain, Body::top_plate) == Approx(eta_for(0.88, M / (1.0 + M), 1000.0)));
}
