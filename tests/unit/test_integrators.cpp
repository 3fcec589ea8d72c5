// Every integrator's measured convergence order on problems with a known
// solution falls in its stated range (integrate/integrator.hpp, methods()),
// on both engines (one shared body); the instability guard fires on each.
#include <catch2/catch.hpp>

#include <cmath>

#include "granref/integrate/integrator.hpp"
#include "granref/scene/binary_collision.hpp"
#include "support/engines.hpp"
#include "support/tolerances.hpp"

using namespace granref;

namespace {

const double pi = std::acos(-1.0);

// A free damped oscillator: one grain alone in the box (no contacts), held by
// an external force F = -k x - c v along x. x(0) = 0.1, v(0) = 0. With
// omega0 = sqrt(k/m), zeta = c/(2 m omega0), omega_d = omega0 sqrt(1 - zeta^2):
//   x(t) = e^{-zeta omega0 t} (x0 cos omega_d t + x0 zeta omega0 / omega_d sin omega_d t)
struct Oscillator {
  double k = 1000.0, c = 0.0, x0 = 0.1;
  System make() const {
    System s = binary_collision(BinaryCollisionSpec{});
    s.p = Particles{};
    // At x = 0 (unwrapped positions are allowed; the box is 40 wide, no image is near),
    // so that dopri5's relative tolerance refers to the oscillation, not to an offset.
    s.p.add(x0, 20.0, 20.0, Body::grain);
    s.n_grains = 1; s.bottom_begin = s.bottom_end = 1;
    const double kk = k, cc = c;
    s.external_forces = [kk, cc](System& sys) { sys.p.fx[0] += -kk * sys.p.x[0] - cc * sys.p.vx[0]; };
    return s;
  }
  // |x - x_exact| omega0 + |v - v_exact|: both in velocity units.
  double error(const System& s) const {
    const double w0 = std::sqrt(k), zeta = c / (2.0 * w0), wd = w0 * std::sqrt(1.0 - zeta * zeta);
    const double t = s.t, a = std::exp(-zeta * w0 * t), B = x0 * zeta * w0 / wd;
    const double x = a * (x0 * std::cos(wd * t) + B * std::sin(wd * t));
    const double v = -zeta * w0 * x + a * (-x0 * wd * std::sin(wd * t) + B * wd * std::cos(wd * t));
    return std::abs(s.p.x[0] - x) * w0 + std::abs(s.p.vx[0] - v);
  }
};

template <class E>
double oscillator_error(Method m, const Oscillator& osc, double dt, double T) {
  System s = osc.make();
  E engine(EngineConfig{s.box, s.contact});
  auto integ = make_integrator(m, StepConfig{dt, 0.5}, 1e-10);
  const long long n = std::llround(T / dt);
  for (long long i = 0; i < n; ++i) integ->step(s, engine);
  return osc.error(s);
}

// An elastic (e = 1) head-on collision of two grains touching at t = 0, run
// for two contact times t_c = pi sqrt(m_eff / k_n) with dt = t_c / n: the
// force's kinks (contact onset and end) sit on the step grid, so every method
// sees a smooth force within its steps and should show its smooth order.
// Exact: the spheres swap velocities and separate at t_c; error measured on
// the relative velocity and gap at 2 t_c.
template <class E>
double collision_error(Method m, int n) {
  BinaryCollisionSpec spec;
  spec.e = 1.0; spec.gap = 0.0; spec.speed = 1.0;
  System s = binary_collision(spec);
  // Moved to the origin (unwrapped positions; no image is near in the 40-wide box):
  // at x ~ 20 the round-off of 6 stages x 512 steps (~1e-12 d) would floor rkn_sb3a's error.
  for (std::size_t i = 0; i < 2; ++i) { s.p.x[i] -= 20.0; s.p.y[i] -= 20.0; s.p.z[i] -= 20.0; }
  const double w = std::sqrt(spec.k_n / 0.5), t_c = pi / w;
  E engine(EngineConfig{s.box, s.contact});
  auto integ = make_integrator(m, StepConfig{t_c / n, 0.5}, 1e-10);
  for (int i = 0; i < 2 * n; ++i) integ->step(s, engine);
  const double v_rel = s.p.vx[1] - s.p.vx[0], gap = s.p.x[1] - s.p.x[0] - spec.d;
  return std::abs(v_rel - spec.speed) + w * std::abs(gap - spec.speed * t_c);
}

// Order from the least-squares slope of log2 err over the three finest dt of
// a halving sequence (the coarser points only show the approach; one pair
// alone is thrown off where an error component changes sign).
double order_of(const std::vector<double>& err) {
  const std::size_t k = err.size();
  // x = -log2 dt relative: 0, 1, 2; slope of y = -log2 err.
  const double y0 = -std::log2(err[k - 3]), y1 = -std::log2(err[k - 2]), y2 = -std::log2(err[k - 1]);
  (void)y1;  // the slope of three equally spaced points is (y2 - y0) / 2 for a least-squares line
  return 0.5 * (y2 - y0);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("each integrator converges at its stated order on a free oscillator", "[integrate]",
                        granref::test::EngineTypes) {
  for (const auto& info : methods()) {
    if (info.method == Method::dopri5) continue;  // adaptive: its knob is the tolerance (next test)
    for (const bool damped : {false, true}) {
      Oscillator osc;
      osc.c = damped ? 10.0 : 0.0;  // zeta = 0.16, like the contact's dashpot at e = 0.88
      // 8 1/8 periods, so that the force at the end is neither zero nor the
      // starting one (symplectic Euler's first-order error is the difference of
      // a half kick at the two ends and cancels over whole periods); dt from
      // T0/40 down by halving (T0 = 2 pi / omega0 = 0.199).
      const double T0 = 2.0 * pi / std::sqrt(osc.k), T = 8.125 * T0;
      std::vector<double> err;
      for (int h = 0; h < 5; ++h) err.push_back(oscillator_error<TestType>(info.method, osc, T0 / (40.0 * (1 << h)), T));
      const double p = order_of(err), expected = damped ? info.order_damped : info.order_conservative;
      INFO(info.name << (damped ? " damped" : " undamped") << ": errors " << err[2] << " " << err[3] << " " << err[4]
                     << ", measured order " << p << ", stated " << expected);
      // A pure power law would give exactly the stated order; the next term of the error
      // series (one order up) at err[2]/err[3] shifts the slope by less than the band.
      CHECK(std::abs(p - expected) < granref::test::order_band);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("dopri5 error falls with its tolerance", "[integrate]", granref::test::EngineTypes) {
  // The controller keeps the local error per sub-step near the tolerance, so
  // h ~ tol^(1/5) and the global error ~ (T/h) tol ~ tol^(4/5): six decades of
  // tolerance give ~4.8 decades of error; we require 4 and an error at
  // tol = 1e-10 within 100x of the tolerance.
  Oscillator osc;
  osc.c = 10.0;
  const double T0 = 2.0 * pi / std::sqrt(osc.k), T = 8.0 * T0;
  auto run = [&](double tol) {
    System s = osc.make();
    TestType engine(EngineConfig{s.box, s.contact});
    // dt = T0 / 4: the output step is long enough not to cap the controller's sub-steps.
    auto integ = make_integrator(Method::dopri5, StepConfig{T0 / 4.0, 0.5}, tol);
    for (int i = 0; i < 32; ++i) integ->step(s, engine);
    return osc.error(s);
  };
  const double e1 = run(1e-4), e2 = run(1e-10);
  INFO("dopri5 error at tol 1e-4: " << e1 << ", at 1e-10: " << e2);
  CHECK(e1 / e2 > 1e4);
  CHECK(e2 < 1e-8);
}

TEMPLATE_LIST_TEST_CASE("each integrator converges at its conservative order on an elastic collision", "[integrate]",
                        granref::test::EngineTypes) {
  for (const auto& info : methods()) {
    if (info.method == Method::dopri5) continue;
    std::vector<double> err;
    for (int n : {16, 32, 64, 128, 256}) err.push_back(collision_error<TestType>(info.method, n));
    const double p = order_of(err);
    // Symplectic Euler is conjugate to Stoermer-Verlet: its positions are
    // leapfrog's and its velocities are offset by a half kick F dt / 2m, a
    // boundary term that vanishes where the force does. From free flight to
    // free flight it is therefore second order (while first order on the
    // oscillator above, measured at a time of non-zero force).
    const int expected = info.method == Method::symplectic_euler ? 2 : info.order_conservative;
    INFO(info.name << ": errors " << err[2] << " " << err[3] << " " << err[4] << ", measured order " << p
                   << ", expected " << expected);
    CHECK(std::abs(p - expected) < granref::test::order_band);
  }
}

TEMPLATE_LIST_TEST_CASE("the instability guard stops every integrator at a far too large step", "[integrate]",
                        granref::test::EngineTypes) {
  // dt = 2 t_c: the spheres pass through each other's overlap bound within a step
  // (speed 10 d per unit time, bound 0.5 d): every method must end in InstabilityError.
  // dopri5 sub-steps instead, as it should at a sensible tolerance; its knob is
  // the tolerance, so it is run at an absurd one (1e3) that accepts any step.
  for (const auto& info : methods()) {
    BinaryCollisionSpec spec;
    spec.speed = 10.0;
    System s = binary_collision(spec);
    TestType engine(EngineConfig{s.box, s.contact});
    const double t_c = pi * std::sqrt(0.5 / spec.k_n);
    auto integ = make_integrator(info.method, StepConfig{2.0 * t_c, 0.5}, 1e3);
    bool threw = false;
    try {
      for (int i = 0; i < 1000; ++i) integ->step(s, engine);
    } catch (const InstabilityError& e) {
      threw = true;
      INFO(info.name << ": " << e.what());
      CHECK(std::string(e.what()).find("unstable at step") != std::string::npos);
    }
    INFO(info.name);
    CHECK(threw);
  }
}

TEST_CASE("the instability guard stops a state with any non-finite position or velocity or spin", "[integrate]") {
  // Every grain's x, v and (with friction) w enter the guard's finiteness test:
  // a single NaN or infinity in any of them, in any grain, must stop the run,
  // and a finite state must not. The plates' and the energies' are tested too.
  using Field = std::vector<double> Particles::*;
  const Field fields[] = {&Particles::x,  &Particles::y,  &Particles::z,  &Particles::vx, &Particles::vy,
                          &Particles::vz, &Particles::wx, &Particles::wy, &Particles::wz};
  const double bad_values[] = {std::nan(""), HUGE_VAL, -HUGE_VAL};
  BinaryCollisionSpec spec;
  spec.mu = 0.5;  // friction: the spins are part of the state
  spec.gap = 0.5;
  const System good = binary_collision(spec);
  REQUIRE(good.n_grains == 2);
  const StepConfig config;
  CHECK_NOTHROW(check_stability(good, config));
  for (Field field : fields)
    for (std::size_t grain = 0; grain < good.n_grains; ++grain)
      for (double bad : bad_values) {
        System s = good;
        (s.p.*field)[grain] = bad;
        INFO("grain " << grain << ", value " << bad);
        CHECK_THROWS_WITH(check_stability(s, config), Catch::Matchers::Contains("not finite"));
      }
  System s = good;
  s.last.U_elastic = std::nan("");
  CHECK_THROWS_WITH(check_stability(s, config), Catch::Matchers::Contains("not finite"));
  s = good;
  s.last.max_overlap = 2.0 * config.max_overlap;
  CHECK_THROWS_WITH(check_stability(s, config), Catch::Matchers::Contains("exceeds the bound"));
}

TEST_CASE("an overlap beyond the bound blames dt only where dt resolves the contact in too few steps",
          "[integrate]") {
  // The grain-grain contact time t_c at the defaults (k_n = 1000) is ~0.070;
  // at dt = t_c / 56 the step is ample and the bound, not dt, is what the
  // message must name; at t_c / 5 it must name dt.
  BinaryCollisionSpec spec;
  spec.gap = 0.5;
  System s = binary_collision(spec);
  const double t_c = contact::contact_time(s.contact.k_n, s.contact.eta_grain_grain(), s.contact.m_eff_grain_grain());
  s.last.max_overlap = 0.2;
  const StepConfig ample{t_c / 56.0, 0.1}, coarse{t_c / 5.0, 0.1};
  CHECK_THROWS_WITH(check_stability(s, ample), Catch::Matchers::Contains("too soft for the bound, not dt") &&
                                                   Catch::Matchers::Contains("integrate.max_overlap") &&
                                                   Catch::Matchers::Contains("scene.plate_block_overlap"));
  CHECK_THROWS_WITH(check_stability(s, coarse), Catch::Matchers::Contains("is too large for k_n"));
  // A non-finite state blames dt at any step.
  s.last.max_overlap = 0.0;
  s.p.vx[0] = std::nan("");
  CHECK_THROWS_WITH(check_stability(s, ample), Catch::Matchers::Contains("is too large for k_n"));
}
