// The sub-models beyond Silbert's model L, against closed forms and an
// independent integration of their continuous laws:
//  - hertz (Silbert's model H): the undamped contact time 2.943 delta_max / v,
//    ~ v^(-1/5); the restitution against impact speed with the dashpot, against
//    the continuous law integrated by Boost.Odeint's RK4 at a step far below
//    granref's (validate/hertz_impact.hpp), and its 1 - e ~ v^(1/5) at weak damping;
//  - rolling sds: a sphere spinning on a fixed sphere under a pressing load
//    slows at the slider's constant torque mu_r R_eff f_n / I exactly; below
//    the slider's limit the rolling spring oscillates with the period
//    2 pi / (R_eff sqrt(k_r / I)) (velocity Verlet's discrete one) and holds
//    a static torque at psi = tau / (R_eff k_r).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <functional>

#include "granref/contact/hertz.hpp"
#include "granref/contact/hertz_material.hpp"
#include "granref/scene/stick_slip.hpp"
#include "support/engines.hpp"
#include "granref/engine/reference_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/protocol/collision.hpp"
#include "granref/scene/binary_collision.hpp"
#include "granref/validate/hertz_impact.hpp"

using namespace granref;

namespace {

BinaryCollisionSpec hertz_on_plate(double e, double v) {
  BinaryCollisionSpec spec;
  spec.normal = contact::Normal::hertz;
  spec.e = e;
  spec.against_plate = true;  // m_eff = m
  spec.speed = v;
  return spec;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("hertz: the undamped contact lasts its closed-form time, which scales as v^(-1/5)", "[contact]", test::EngineTypes) {
  for (double v : {0.01, 0.1, 1.0}) {
    INFO("impact speed " << v);
    BinaryCollisionSpec spec = hertz_on_plate(1.0, v);  // e = 1: eta = 0
    const double t_c = contact::hertz_contact_time(spec.k_n, spec.d, 1.0, v);
    const double dt = t_c / 2000;
    spec.gap = 0.25 * v * dt;
    System s = binary_collision(spec);
    TestType engine(EngineConfig{s.box, s.contact});
    const StepConfig cfg{dt, 0.5};
    evaluate_forces(s, engine);
    long long in_contact = 0;
    bool touched = false;
    for (long long k = 0; k < 100000; ++k) {
      velocity_verlet_step(s, engine, cfg);
      double gap = 0.0;
      pair_normal_speed(s, spec.d, gap);
      if (gap < 0) { touched = true; ++in_contact; }
      else if (touched) break;
    }
    // The contact's start and end each fall somewhere inside a step: the
    // count of steps in contact is t_c / dt to within 2 steps; velocity
    // Verlet's own error in the duration is O((omega dt)^2), 1e-6 of t_c here.
    CHECK(std::abs(double(in_contact) * dt - t_c) <= 2 * dt);
  }
  // The closed form's speed dependence itself: t_c(0.01) / t_c(1) = 100^(1/5).
  CHECK(contact::hertz_contact_time(1000, 1, 1, 0.01) / contact::hertz_contact_time(1000, 1, 1, 1.0) ==
        Approx(std::pow(100.0, 0.2)).epsilon(1e-12));
}

TEMPLATE_LIST_TEST_CASE("hertz: restitution against impact speed follows the continuous law, its jitter shrinking with dt",
          "[contact]", test::EngineTypes) {
  // One discrete collision's restitution depends on where the contact begins
  // within a step (docs/design.md "Integrator"); over 32 starts spread
  // uniformly across a step the continuous law's value lies inside the range
  // of the discrete ones and the mean is within half that range of it, and
  // the range (the jitter) shrinks at least as dt does (first order; it was
  // measured to shrink faster, as the Hertzian dashpot vanishes at contact).
  for (double v : {0.01, 0.1, 1.0}) {
    INFO("impact speed " << v);
    const BinaryCollisionSpec spec = hertz_on_plate(0.88, v);
    const System s0 = binary_collision(spec);
    const double eta = s0.contact.eta_of(Body::grain, Body::fixed);
    const double e_ref = validation::hertz_restitution(spec.k_n, eta, 1.0, spec.d, v);
    const double t_c = contact::hertz_contact_time(spec.k_n, spec.d, 1.0, v);
    double previous_jitter = INFINITY;
    for (int n : {20, 40, 80}) {
      const PhaseAveragedRestitution r = phase_averaged_restitution(spec, t_c / n, 32, TestType::kind);
      INFO("dt = t_c/" << n << ": continuous " << e_ref << ", discrete " << r.min << " .. " << r.max << ", mean " << r.mean);
      CHECK(r.min <= e_ref);
      CHECK(e_ref <= r.max);
      CHECK(std::abs(r.mean - e_ref) <= 0.5 * (r.max - r.min));
      CHECK(r.max - r.min <= 0.6 * previous_jitter);
      previous_jitter = r.max - r.min;
    }
  }
}

TEST_CASE("hertz: the restitution rises as impacts slow, 1 - e ~ v^(1/5) at weak damping", "[contact]") {
  // The continuous law's asymptotics (Schwager and Poeschel 2008, for a
  // dashpot ~ sqrt(delta) delta'): 1 - e = c gamma v^(1/5) + O(gamma^2 v^(2/5)).
  // With the hooke eta of e = 0.999 the second term is below 1e-3 of the
  // first, so the log-log slope over two decades is 1/5 to 1%.
  const double k_n = 1000, d = 1;
  const double eta = contact::eta_for(0.999, 1.0, k_n);
  const double a = 1 - validation::hertz_restitution(k_n, eta, 1.0, d, 0.01);
  const double b = 1 - validation::hertz_restitution(k_n, eta, 1.0, d, 1.0);
  CHECK(std::log(b / a) / std::log(100.0) == Approx(0.2).epsilon(0.01));
  // And granref's own collisions at the paper's damping: e falls as v grows.
  const double e_slow = phase_averaged_restitution(hertz_on_plate(0.88, 0.01), 1e-3, 8, "cell_list").mean;
  const double e_fast = phase_averaged_restitution(hertz_on_plate(0.88, 1.0), 1e-3, 8, "cell_list").mean;
  CHECK(e_slow > e_fast);
}

namespace {
// A grain (particle 0) on a fixed sphere (particle 1) along z, pressed by a
// load F0 at its static overlap F0 / k_n (at rest: f_n = F0 exactly), spinning
// about x at w0. Friction all but off (mu = 1e-9: the tangential torque is
// below 1e-8 of the rolling one), rolling sds with mu_r, k_r = k_t, gamma_r.
// The load F0 toward the fixed sphere (+z), a lateral tether (k = 100) that
// keeps the grain on top (pressed on a sphere it sits in an unstable
// equilibrium: round-off would roll it off within ~20 time units), and an
// external torque tau_x. Both act through the centre or on the spin only: the
// rolling law sees the same contact.
std::function<void(System&)> pressing(double F0, double x0, double y0, double tau_x) {
  return [=](System& sys) {
    sys.p.fz[0] += F0;
    sys.p.fx[0] -= 100.0 * (sys.p.x[0] - x0);
    sys.p.fy[0] -= 100.0 * (sys.p.y[0] - y0);
    sys.p.tx[0] += tau_x;
  };
}
struct PressedSphere {
  System s;
  double F0, I, R_eff;
};
PressedSphere pressed_sphere(double w0, double mu_r, double gamma_r, double F0 = 1.0) {
  BinaryCollisionSpec spec;
  spec.against_plate = true;
  spec.direction = {0.0, 0.0, 1.0};  // from the grain to the fixed sphere
  spec.speed = 0.0;
  spec.mu = 1e-9;
  spec.rolling = true;
  spec.mu_r = mu_r;
  spec.gamma_r = gamma_r;
  spec.e = 0.5;
  PressedSphere p{binary_collision(spec), F0, sphere_inertia(spec.m, spec.d), 0.25 * spec.d};
  System& s = p.s;
  s.p.z[0] = s.p.z[1] - (spec.d - F0 / spec.k_n);  // static overlap
  s.p.vx[0] = 0.0;
  s.p.wx[0] = w0;
  s.external_forces = pressing(F0, s.p.x[0], s.p.y[0], 0.0);
  return p;
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("rolling sds: a spinning sphere slows at the slider's torque mu_r R_eff f_n / I", "[contact][rolling]", test::EngineTypes) {
  const double mu_r = 0.1, w0 = 10.0, dt = 5e-3;
  PressedSphere p = pressed_sphere(w0, mu_r, 0.0);
  TestType engine(EngineConfig{p.s.box, p.s.contact});
  const StepConfig cfg{dt, 0.5};
  evaluate_forces(p.s, engine);
  const double alpha = mu_r * p.R_eff * p.F0 / p.I;  // 0.25 per unit time at these values
  // The first evaluation (dt = 0, no displacement yet) holds only the dashpot,
  // 0 here: the torque starts with the first step's spring, already past the
  // slider (k_r R_eff w0 dt = 3.6 > mu_r F0 = 0.1), so from there w falls by
  // alpha dt every step. A constant torque is integrated exactly by velocity
  // Verlet; the rest is round-off and the tangential torque (< 1e-8 of it).
  for (int k = 1; k <= 2000; ++k) velocity_verlet_step(p.s, engine, cfg);
  const double t = 2000 * dt;
  const double expected = w0 - alpha * (t - 0.5 * dt);  // the first half kick had no torque
  CHECK(p.s.p.wx[0] == Approx(expected).epsilon(1e-8));
  CHECK(std::abs(p.s.p.wy[0]) < 1e-8);
  CHECK(p.s.history.roll.size() == 3);
}

TEMPLATE_LIST_TEST_CASE("rolling sds: below the slider the rolling spring oscillates and holds a static torque", "[contact][rolling]", test::EngineTypes) {
  const double dt = 5e-3;
  SECTION("the period is 2 pi / (R_eff sqrt(k_r / I)), velocity Verlet's discrete one") {
    PressedSphere p = pressed_sphere(0.005, 0.1, 0.0);  // k_r R_eff theta_max = 0.027 < mu_r F0 = 0.1
    const double k_r = p.s.contact.roll.k_r;
    const double omega = p.R_eff * std::sqrt(k_r / p.I);
    // velocity Verlet's harmonic oscillator: sin(omega_d dt / 2) = omega dt / 2
    const double period = 2 * M_PI / (2.0 / dt * std::asin(0.5 * omega * dt));
    TestType engine(EngineConfig{p.s.box, p.s.contact});
    const StepConfig cfg{dt, 0.5};
    evaluate_forces(p.s, engine);
    std::vector<double> down_crossings;  // w from + to -
    double prev = p.s.p.wx[0];
    for (int k = 1; k <= 4000; ++k) {
      velocity_verlet_step(p.s, engine, cfg);
      const double w = p.s.p.wx[0];
      if (prev > 0 && w <= 0) down_crossings.push_back(p.s.t - dt * w / (w - prev));
      prev = w;
    }
    REQUIRE(down_crossings.size() >= 10);
    const double measured = (down_crossings.back() - down_crossings.front()) / double(down_crossings.size() - 1);
    // Linear interpolation of a sine at its zero is exact to O((omega dt)^3);
    // over 40 periods the mean period carries that over 40: 1e-5 relative.
    CHECK(measured == Approx(period).epsilon(1e-5));
    CHECK(std::abs(period / (2 * M_PI / omega) - 1) < (omega * dt) * (omega * dt) / 20);  // and near the continuous one
  }
  SECTION("a torque below the limit is held at psi = tau / (R_eff k_r)") {
    PressedSphere p = pressed_sphere(0.0, 0.1, 2.0);
    const double tau = 0.5 * 0.1 * p.R_eff * p.F0;  // half the slider's limit
    p.s.external_forces = pressing(p.F0, p.s.p.x[0], p.s.p.y[0], tau);
    TestType engine(EngineConfig{p.s.box, p.s.contact});
    const StepConfig cfg{dt, 0.5};
    evaluate_forces(p.s, engine);
    // gamma_r R_eff^2 / I = 1.25 per unit time against omega = 13.4: underdamped,
    // decaying as exp(-0.63 t); after t = 50 the transient is below 1e-13.
    for (int k = 1; k <= 10000; ++k) velocity_verlet_step(p.s, engine, cfg);
    REQUIRE(p.s.history.roll.size() == 3);
    const double psi = std::sqrt(p.s.history.roll[0] * p.s.history.roll[0] + p.s.history.roll[1] * p.s.history.roll[1] +
                                 p.s.history.roll[2] * p.s.history.roll[2]);
    CHECK(psi == Approx(tau / (p.R_eff * p.s.contact.roll.k_r)).epsilon(1e-6));
    CHECK(std::abs(p.s.p.wx[0]) < 1e-10);
  }
}

TEST_CASE("tsuji_collision: undamped it is Hertz's closed forms, damped it is shallower, deepest sooner and below e = 1", "[contact][material]") {
  // alpha = 0: energy x'^2/2 + (2/5) x^(5/2) = 1/2 is conserved, so x_max =
  // (5/4)^(2/5), the return speed is 1, and the time to the deepest point is
  // x_max int_0^1 (1 - u^(5/2))^(-1/2) du = x_max (2/5) B(2/5, 1/2), the
  // contact twice that (Hertz; Chung & Ooi's 2.868 (m*^2/(R* E*^2 v))^(1/5)).
  // Runge-Kutta at 20000 steps: 1e-9 on all of them (its own error is far
  // below; the end's linear interpolation is O(h^2) = 1e-8 in v, 1e-9 at the
  // speed 1 it ends with when undamped, where x'' -> 0).
  const contact::TsujiCollision c = contact::tsuji_collision(0.0, false);
  const double x_max = std::pow(1.25, 0.4);
  const double quarter = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  CHECK(std::abs(c.x_max - x_max) < 1e-9);
  CHECK(std::abs(c.s_max - x_max * quarter) < 1e-9);
  CHECK(std::abs(c.s_c - 2.0 * x_max * quarter) < 1e-9);
  CHECK(std::abs(c.e - 1.0) < 1e-9);
  // the clamp changes nothing without a dashpot
  const contact::TsujiCollision cc = contact::tsuji_collision(0.0, true);
  CHECK(std::abs(cc.s_c - c.s_c) < 1e-9);
  // damped: the restitution is tsuji_restitution's, the overlap shallower, and
  // with the clamp the spheres part later than the force ends but before the
  // unclamped contact's attractive tail would let them
  for (double e : {0.2, 0.5, 0.8}) {
    const double alpha = contact::tsuji_alpha(e);
    for (bool clamp : {false, true}) {
      const contact::TsujiCollision d = contact::tsuji_collision(alpha, clamp);
      CHECK(d.e == contact::tsuji_restitution(alpha, clamp));
      CHECK(d.x_max < x_max);
      if (clamp) CHECK(d.e > contact::tsuji_collision(alpha, false).e);  // no attractive tail to take speed
      CHECK(d.s_max < c.s_max);
      CHECK(d.e < 1.0);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("hertz_material with tsuji: the restitution is tsuji_restitution(alpha) at every speed",
                        "[contact][material]", test::EngineTypes) {
  // Two grains of steel-like constants in SI (R = 0.01 m, rho = 7800 kg/m^3,
  // E = 2e11 Pa, nu = 0.3) head on at 0.1 and at 3 m/s, frictionless: Tsuji's
  // dashpot scales as the Hertzian spring, so the restitution is the
  // dimensionless collision's, tsuji_restitution(alpha), whatever the speed.
  // At t_c / 2000 per step velocity Verlet's error in e is O((dt/t_c)),
  // within 1e-3 (the hooke law's modified-equation shift at this resolution
  // is eta dt / m_eff ~ 4e-4, docs/design.md "Integrator").
  //
  // Tsuji's alpha(e) (LAMMPS' polynomial) is a fit for a dashpot of twice
  // the reduced mass, alpha sqrt(2 m_eff k): the restitution it gives there is
  // e to 2e-3 over e in [0.3, 0.95]. pair granular (and granref, to agree with
  // it) puts m_eff: the realised restitution is then above e (0.853 for e =
  // 0.8), known from tsuji_restitution (docs/model.md "Hertz-Mindlin from
  // material constants").
  for (double e_fit : {0.3, 0.5, 0.7, 0.8, 0.9, 0.95})
    CHECK(std::abs(contact::tsuji_restitution(std::sqrt(2.0) * contact::tsuji_alpha(e_fit), false) - e_fit) < 2e-3);
  const double R = 0.01, rho = 7800.0, E = 2e11, nu = 0.3, e = 0.8;
  const double m = rho * 4.0 / 3.0 * M_PI * R * R * R;
  const double alpha = contact::tsuji_alpha(e);
  const double e_exact = contact::tsuji_restitution(alpha, false);
  CHECK(e_exact > e + 0.05);  // 0.8534: LAMMPS' tsuji at e = 0.8
  for (double v : {0.1, 3.0}) {
    System s;
    s.box = Box{1.0, 1.0};
    s.m = m;
    Params P;
    P.contact.normal = "hertz_material";
    P.contact.damping = "tsuji";
    P.contact.e = e;
    P.contact.mu = 0.0;
    P.materials = {MaterialParams{E, nu}};
    P.scene.d = 2.0 * R;
    P.scene.m = m;
    s.contact = contact_model_for(P);
    s.p.add(0.5 - R - 1e-4, 0.5, 0.5, Body::grain);
    s.p.add(0.5 + R + 1e-4, 0.5, 0.5, Body::grain);
    s.p.vx[0] = 0.5 * v;
    s.p.vx[1] = -0.5 * v;
    s.n_grains = s.bottom_begin = s.bottom_end = 2;
    give_own_sizes(s, {R, R}, {m, m});
    // undamped Hertzian contact time of the pair (m_eff = m/2, R* = R/2, E* = E/(2(1-nu^2)))
    const double E_star = E / (2.0 * (1.0 - nu * nu));
    const double t_c = contact::hertz_contact_time(4.0 / 3.0 * E_star * std::sqrt(0.5 * R), 1.0, 0.5 * m, v);
    const double dt = t_c / 2000.0;
    TestType engine(EngineConfig{s.box, s.contact});
    evaluate_forces(s, engine);
    const StepConfig cfg{dt, 0.5 * R};
    bool touched = false;
    for (int k = 0; k < 1000000; ++k) {
      velocity_verlet_step(s, engine, cfg);
      touched = touched || s.last.n_contacts > 0;
      if (touched && s.last.n_contacts == 0) break;
    }
    REQUIRE(touched);
    const double e_measured = (s.p.vx[1] - s.p.vx[0]) / v;
    INFO("v = " << v << ": e measured " << e_measured << ", tsuji_restitution " << e_exact);
    CHECK(std::abs(e_measured - e_exact) <= 1e-3);
  }
}
