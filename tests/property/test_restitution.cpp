// Restitution of binary collisions, grain-grain and grain-plate, clamped or
// not, on both engines, over random impact speeds (1e-4 .. 1) and directions.
//
// Analysis of the error (docs/design.md, "Restitution and dt").
// 1. Phase jitter. Where contact begins and ends between two steps decides
//    how long the discrete dashpot acts: a single collision's restitution
//    jitters by O(eta dt / m_eff) = O(2 zeta omega_0 dt) with the phase of
//    the step grid (1.8e-2 at the paper's dt). We therefore average over
//    n_phases initial gaps spread uniformly over one step of travel; the
//    average of a bounded piecewise-smooth function over a uniform grid of
//    n points errs by O(jitter / n), 2e-5 at the paper's dt with 1024 phases.
// 2. First order. The dashpot sees the half-step velocity v(t - h), h = dt/2;
//    to first order v(t - h) = v - h a, so the discrete collision obeys the
//    modified equation (m_eff - eta h) a = -k_n delta - eta v: the exact
//    spring-dashpot with mass m' = m_eff - eta h, whose restitution e'(dt)
//    gives the first-order error c1 dt = e'(dt) - e in closed form.
// Assertions: (a) in the asymptotic range (dt = t_c/56 .. t_c/225) halving dt
// halves the error: measured order in [0.75, 1.25]; (b) at the smallest dt the
// error equals c1 dt to 10% (the remainder is O(dt^2): relative to c1 dt it
// is O(omega_0 dt) = 0.014 there); (c) at the paper's dt, |e(dt) - e| <=
// 2 |c1| dt: the first-order estimate with the O(dt^2) remainder allowed to
// be as large again (there omega_0 dt = 0.22; measured remainder 0.5 |c1| dt).
// The scheme is linear in the velocities, so the result cannot depend on the
// impact speed; the random speeds check that nothing else makes it so.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "granref/contact/spring_dashpot.hpp"
#include "granref/scene/binary_collision.hpp"
#include "granref/protocol/collision.hpp"
#include "support/engines.hpp"
#include "support/tolerances.hpp"

using namespace granref;

namespace {

constexpr int n_phases = 1024;  // initial gaps spread over one step of travel

// eta written out here, independently of contact::eta_for, so that a wrong
// damping in the library cannot move the test's target with it.
double independent_eta(const BinaryCollisionSpec& spec, double m_eff) {
  const double l = std::log(spec.e);
  return 2.0 * (-l / std::sqrt(M_PI * M_PI + l * l)) * std::sqrt(m_eff * spec.k_n);
}

double modified_equation_restitution(const BinaryCollisionSpec& spec, double dt) {
  const double m_eff = spec.against_plate ? spec.m : 0.5 * spec.m;
  const double eta = independent_eta(spec, m_eff);
  const double m_mod = m_eff - eta * 0.5 * dt;
  return spec.clamp ? contact::restitution_clamped(spec.k_n, eta, m_mod)
                    : contact::restitution(spec.k_n, eta, m_mod);
}

// The analytic restitution: e itself unclamped; the clamped formula (checked
// against an ODE solution in test_contact.cpp) when clamping is on.
double target_restitution(const BinaryCollisionSpec& spec) {
  return spec.clamp ? modified_equation_restitution(spec, 0.0) : spec.e;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("restitution converges to e at first order", "[restitution]", test::EngineTypes) {
  rc::prop("binary collisions at random speed and direction", [](bool against_plate, bool clamp) {
    BinaryCollisionSpec spec;
    spec.against_plate = against_plate;
    spec.clamp = clamp;
    spec.speed = std::pow(10.0, *rc::gen::map(rc::gen::inRange(0, 1000001), [](int k) { return -4.0 + 4.0 * k / 1e6; }));
    const double th = *rc::gen::map(rc::gen::inRange(0, 1000001), [](int k) { return M_PI * k / 1e6; });
    const double ph = *rc::gen::map(rc::gen::inRange(0, 1000001), [](int k) { return 2 * M_PI * k / 1e6; });
    spec.direction = {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
    const double dt_paper = 5e-3;
    const double e_target = target_restitution(spec);
    auto error = [&](double dt) {
      return phase_averaged_restitution(spec, dt, n_phases, TestType::kind).mean - e_target;
    };
    auto first_order = [&](double dt) { return modified_equation_restitution(spec, dt) - e_target; };

    const double err_paper = error(dt_paper);
    RC_LOG() << "speed " << spec.speed << " e(dt) - e = " << err_paper << ", c1 dt = " << first_order(dt_paper) << "\n";
    RC_ASSERT(std::abs(err_paper) <= 2.0 * std::abs(first_order(dt_paper)));

    const double dts[3] = {dt_paper / 4, dt_paper / 8, dt_paper / 16};
    const double errs[3] = {error(dts[0]), error(dts[1]), error(dts[2])};
    for (int k = 0; k < 2; ++k) {
      const double order = std::log2(errs[k] / errs[k + 1]);
      RC_LOG() << "order between dt = " << dts[k] << " and " << dts[k + 1] << ": " << order << "\n";
      RC_ASSERT(order >= 1.0 - test::order_band);
      RC_ASSERT(order <= 1.0 + test::order_band);
    }
    const double ratio = errs[2] / first_order(dts[2]);
    RC_ASSERT(ratio >= 0.9);
    RC_ASSERT(ratio <= 1.1);
  });
}
