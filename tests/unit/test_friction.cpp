// The tangential sub-model `history` against analytic single contacts, on both
// engines: the Coulomb limit under a ramped shear (exact), the history's sign
// for translation and for spin, an oblique impact in the gross-sliding regime
// (Delta v_t = -mu Delta v_n, Delta w = (5/2) mu Delta v_n / R), the sticking
// tangential oscillation's period (2 pi sqrt(m/k_n) for k_t = 2/7 k_n), a
// grain launched sliding that ends rolling at 5/7 of its speed, the
// convergence of a sticking impact's tangential restitution, and the torques'
// lever arms (the pair's angular momentum balance). Each derivation is beside
// its test.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <vector>

#include "granref/contact/dispatch.hpp"
#include "granref/integrate/integrator.hpp"
#include "granref/io/case_file.hpp"
#include "granref/scene/binary_collision.hpp"
#include "support/engines.hpp"
#include "support/tolerances.hpp"

using namespace granref;

namespace {

constexpr double kMu = 0.5, kE = 0.88;

// A grain (0) below a fixed sphere (1, a bottom-plate grain: infinite mass, no
// spin) along +z, surfaces `gap` apart, with friction mu and k_t = 2/7 k_n.
System grain_under_fixed(double k_n, double gap, bool clamp = false) {
  BinaryCollisionSpec spec;
  spec.k_n = k_n; spec.e = kE; spec.clamp = clamp; spec.against_plate = true;
  spec.direction = {0.0, 0.0, 1.0};
  spec.gap = gap;
  spec.speed = 0.0;
  System s = binary_collision(spec);
  s.contact.with_friction(kMu, 2.0 / 7.0, 0.0);
  return s;
}

template <class E>
E engine_for(const System& s) {
  return E(EngineConfig{s.box, s.contact});
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("a ramped shear sticks until mu f_n, then slides at mu f_n", "[friction]", test::EngineTypes) {
  // Grain 0 pressed into the fixed sphere (overlap delta, at rest normally:
  // f_n = k_n delta), its surface moved tangentially at u by translation or
  // by spin; positions held, so the history is the only thing that changes:
  // xi_k = u k dt exactly and F_t = -min(k_t |xi|, mu f_n) along xi.
  const double k_n = 1000.0, delta = 0.01, dt = 1e-3, u = 0.047;  // no step lands on the limit exactly
  System s = grain_under_fixed(k_n, -delta);
  const bool by_spin = GENERATE(false, true);
  // Surface of 0 moving at +u along x relative to 1's: j = 1 sees v_t = -u x.
  // By translation: v_0 = +u x. By spin: v_t = -(R w_0) x n with n = +z, so
  // w_0 = -(u / R) y gives (R w_0) x n = -u (y x z) = -u x and v_t = +u x for j...
  // relative to i = 0 the same as v_j - v_i = -u x: both set xi of j along -x.
  const double R = 0.5 * s.contact.d;
  if (by_spin) s.p.wy[0] = u / R;  // (R w) x n = u (y x z) = u x, so v_t = -u x
  else s.p.vx[0] = u;              // v_j - v_i = -u x
  auto engine = engine_for<TestType>(s);
  const double k_t = s.contact.tangential.k_t, limit = kMu * k_n * delta;
  ContactHistory h, next;
  int stuck = 0, slid = 0, held_at_half = 0, near_not_sliding = 0;
  for (int k = 1; k <= 500; ++k) {
    const ForceSummary sum = engine.compute_forces(s.p, h, next, dt);
    std::swap(h, next);
    const double spring = k_t * u * k * dt;
    const double expect = std::min(spring, limit);
    // force on j = 1 along +x (opposing its -x displacement); on i = 0 along -x
    INFO("step " << k << (by_spin ? " (spin)" : " (translation)"));
    REQUIRE(s.p.fx[1] == Approx(expect).epsilon(1e-12));
    REQUIRE(s.p.fx[0] == Approx(-expect).epsilon(1e-12));
    REQUIRE(s.p.fz[1] == Approx(k_n * delta).epsilon(1e-12));
    // torque on 0: its force -expect x at its contact point R z: R z x (-expect x) = -R expect y
    REQUIRE(s.p.ty[0] == Approx(-R * expect).epsilon(1e-12));
    // The screen's observables (replica bins n_contacts, n_sliding,
    // n_near_limit): one contact; sliding exactly when the spring would pass
    // mu f_n; near its limit exactly when |F_t| before the cut passes
    // 0.9 mu f_n (the screen's definition, written here as a number so that
    // a changed near_limit_share fails), so a contact held at 0.5 mu f_n is
    // neither. The thresholds are exact comparisons of the law's own numbers.
    REQUIRE(sum.n_contacts == 1u);
    REQUIRE(sum.n_sliding == (spring > limit ? 1u : 0u));
    REQUIRE(sum.n_near_limit == (spring > 0.9 * limit ? 1u : 0u));
    if (std::abs(spring / limit - 0.5) < 0.05) {
      REQUIRE(sum.n_sliding == 0u);
      REQUIRE(sum.n_near_limit == 0u);
      ++held_at_half;
    }
    if (spring > 0.9 * limit && spring <= limit) ++near_not_sliding;
    (spring > limit ? slid : stuck) += 1;
    if (spring <= limit) REQUIRE(sum.U_tangential == Approx(0.5 * spring * spring / k_t).epsilon(1e-12));
  }
  CHECK(stuck > 50);
  CHECK(slid > 50);
  CHECK(held_at_half > 10);      // ~37 steps have the spring within 0.45-0.55 mu f_n
  CHECK(near_not_sliding > 10);  // ~37 steps between 0.9 and 1 mu f_n
}

TEMPLATE_LIST_TEST_CASE("an oblique impact in the gross-sliding regime", "[friction]", test::EngineTypes) {
  // A sphere hitting a fixed sphere with v_t0 / v_n0 >= 3.5 mu (1 + e) slides
  // throughout (its contact point's slip, reduced by mu J_n (1/m + R^2/I) =
  // 3.5 mu J_n / m, never reaches zero), so with J_n the normal impulse:
  //   Delta v_t = -mu J_n / m,  Delta w = R mu J_n / I = (5/2) mu J_n / (m R).
  // Clamped normal force (f_n >= 0) so that int |f_n| = J_n. Deviations, as
  // fractions of mu J_n: the normal's turn during contact, at most
  // theta = v_t0 t_c / d; the initial sticking while the spring loads,
  // t_s ~ mu eta v_n0 / (k_t v_t0 - mu k_n v_n0), worth mu eta v_n0 t_s / J_n;
  // and one step's impulse mu f_max dt / J_n ~ (pi/2) dt / t_c.
  const double k_n = 1e8, v_n0 = 1.0, v_t0 = 5.0;
  REQUIRE(v_t0 / v_n0 > 3.5 * kMu * (1 + kE));
  System s = grain_under_fixed(k_n, 1e-5, true);
  const double m = s.m, R = 0.5 * s.contact.d, eta = s.contact.eta_of(Body::grain, Body::fixed);
  const double t_c = contact::contact_time(k_n, eta, m), dt = t_c / 2000;
  s.p.vz[0] = v_n0;
  s.p.vx[0] = v_t0;
  auto engine = engine_for<TestType>(s);
  const StepConfig cfg{dt, 0.5};
  evaluate_forces(s, engine);
  bool touched = false;
  for (long long k = 0; k < 1000000; ++k) {
    velocity_verlet_step(s, engine, cfg);
    if (s.last.n_contacts) touched = true;
    if (touched && !s.last.n_contacts) break;
  }
  REQUIRE(touched);
  const double J_n = m * (v_n0 - s.p.vz[0]);  // impulse of the fixed sphere on the grain, along -z
  const double dvt = s.p.vx[0] - v_t0, dw = s.p.wy[0];
  const double theta = v_t0 * t_c / s.contact.d;
  const double k_t = s.contact.tangential.k_t;
  const double t_s = kMu * eta * v_n0 / (k_t * v_t0 - kMu * k_n * v_n0);
  const double tol = theta + kMu * eta * v_n0 * t_s / J_n + 0.5 * M_PI * dt / t_c;
  INFO("J_n = " << J_n << ", dv_t = " << dvt << ", dw = " << dw << ", tolerance " << tol);
  REQUIRE(J_n > m * v_n0);  // it rebounded
  CHECK(std::abs(dvt / (-kMu * J_n / m) - 1.0) <= tol);
  // friction at the top of the grain points -x: its torque R z x (-F x) = -R F y
  CHECK(std::abs(dw / (-2.5 * kMu * J_n / (m * R)) - 1.0) <= tol);
}

TEMPLATE_LIST_TEST_CASE("the sticking tangential oscillation has the normal one's period", "[friction]",
                        test::EngineTypes) {
  // A grain pressed against the fixed sphere by a body force g (overlap
  // m g / k_n, at rest normally), its surface given a small tangential speed
  // u0 (k_t u0 / omega < mu m g: it sticks). Translation and spin are
  // coupled by the spring: the contact point's inertia is m_t with
  // 1/m_t = 1/m + R^2/I = 3.5/m, so omega_t^2 = k_t / m_t = k_n / m for k_t = 2/7 k_n.
  // Velocity Verlet's period of that oscillator is exactly
  // T_VV = 2 pi dt / (2 asin(omega dt / 2)). Beyond it: the normal force's
  // geometric stiffness (the line of centres turns as the grain moves), f_n/d
  // against k_t/m_t ~ k_n: omega^2 moves by at most f_n / (k_n d) relative, the
  // period by half of that; zero crossings by linear interpolation are exact
  // to O((omega dt)^3) per crossing, averaged over 40 half-periods.
  const double k_n = 1000.0, g = 0.1, u0 = 0.002, dt = 5e-3;
  System s = grain_under_fixed(k_n, -g / k_n);
  s.external_forces = [g](System& sys) { sys.p.fz[0] += sys.m * g; };  // toward the fixed sphere above
  s.p.vx[0] = u0;
  const double R = 0.5 * s.contact.d, omega = std::sqrt(k_n / s.m);
  REQUIRE(s.contact.tangential.k_t * u0 / omega < kMu * s.m * g);
  auto engine = engine_for<TestType>(s);
  const StepConfig cfg{dt, 0.5};
  evaluate_forces(s, engine);
  // surface velocity of the grain at the contact (top, +z): v_x + (w x R z)_x = v_x + R w_y
  auto slip = [&] { return s.p.vx[0] + R * s.p.wy[0]; };
  std::vector<double> crossings;
  double prev = slip();
  for (int k = 1; k <= 20000 && crossings.size() < 41; ++k) {
    velocity_verlet_step(s, engine, cfg);
    REQUIRE(s.last.n_sliding == 0);
    const double now = slip();
    if ((prev > 0) != (now > 0)) crossings.push_back(s.t - dt * now / (now - prev));
    prev = now;
  }
  REQUIRE(crossings.size() == 41);
  const double T = 2.0 * (crossings.back() - crossings.front()) / 40.0;
  const double T_vv = 2.0 * M_PI * dt / (2.0 * std::asin(0.5 * omega * dt));
  const double wdt = omega * dt;
  INFO("period " << T << " against velocity Verlet's " << T_vv << " (continuous " << 2 * M_PI / omega << ")");
  CHECK(std::abs(T / T_vv - 1.0) <= 0.5 * s.m * g / (k_n * s.contact.d) + wdt * wdt * wdt / 40.0);
}

TEMPLATE_LIST_TEST_CASE("a grain launched sliding ends rolling at 5/7 of its speed", "[friction]", test::EngineTypes) {
  // A grain sliding on a fixed sphere, held on it by a body force g toward
  // that sphere's centre (a flat wall's stand-in: granref has spheres only).
  // The normal force, the friction and the body force all act through the
  // contact point, so the angular momentum about it is conserved:
  // m R v0 = m R v + I w with rolling (v = R w) at the end: v = v0 / (1 + I/(m R^2)) = 5/7 v0,
  // whatever the friction law's details. Deviations: the law's torque arm is
  // R = d/2 where the contact point is r/2 = R - delta/2 from the centre, which
  // changes that angular momentum at delta n x F_t: over the sliding phase at
  // most delta times the tangential impulse, (2/7) m v0 delta, relative
  // (2/7) delta / R; and the tangential spring's oscillation left at the end
  // of sliding, slip speed at most mu m g / (m_t omega_t) (m_t = 2m/7,
  // omega_t = sqrt(k_n/m)), damped by gamma_t at the rate 7 gamma_t / 4
  // (m_eff gamma_t / (2 m_t)) for the time since the last sliding step.
  const double k_n = 1e5, g = 10.0, v0 = 0.5, gamma_t = 20.0;
  System s = grain_under_fixed(k_n, -g / k_n);
  s.contact.with_friction(kMu, 2.0 / 7.0, gamma_t);
  s.external_forces = [g](System& q) {
    const double dx = q.p.x[1] - q.p.x[0], dy = q.p.y[1] - q.p.y[0], dz = q.p.z[1] - q.p.z[0];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    q.p.fx[0] += q.m * g * dx / r; q.p.fy[0] += q.m * g * dy / r; q.p.fz[0] += q.m * g * dz / r;
  };
  s.p.vx[0] = v0;
  const double R = 0.5 * s.contact.d, m = s.m, omega_t = std::sqrt(k_n / m), m_t = 2.0 * m / 7.0;
  auto engine = engine_for<TestType>(s);
  const StepConfig cfg{M_PI / omega_t / 25.0, 0.5};
  evaluate_forces(s, engine);
  const long long n = std::llround(0.3 / cfg.dt);
  long long last_sliding = -1;
  for (long long k = 0; k < n; ++k) {
    velocity_verlet_step(s, engine, cfg);
    REQUIRE(s.last.n_contacts == 1);
    if (s.last.n_sliding) last_sliding = k;
  }
  REQUIRE(last_sliding > 0);       // it slid ...
  REQUIRE(last_sliding < n / 2);   // ... and then stopped sliding
  const double v = std::sqrt(s.p.vx[0] * s.p.vx[0] + s.p.vy[0] * s.p.vy[0] + s.p.vz[0] * s.p.vz[0]);
  const double w = std::sqrt(s.p.wx[0] * s.p.wx[0] + s.p.wy[0] * s.p.wy[0] + s.p.wz[0] * s.p.wz[0]);
  const double delta = g * m / k_n;
  const double oscillation = kMu * m * g / (m_t * omega_t) * std::exp(-1.75 * gamma_t * (n - last_sliding) * cfg.dt);
  INFO("v / v0 = " << v / v0 << ", R w / v = " << R * w / v << ", left oscillation bound " << oscillation);
  CHECK(std::abs(v / (5.0 / 7.0 * v0) - 1.0) <= (2.0 / 7.0) * delta / R + oscillation / v);
  CHECK(std::abs(R * w / v - 1.0) <= 2.0 * oscillation / v);  // rolling: the slip v - R w is the oscillation's
}

TEMPLATE_LIST_TEST_CASE("a sticking impact's tangential restitution converges at first order", "[friction]",
                        test::EngineTypes) {
  // v_t0 / v_n0 = 0.5, well below 3.5 mu (1 + e): the contact sticks for part
  // of the impact and there is no closed form (the spring's phase at
  // separation matters). The tangential restitution beta (the contact point's
  // slip after over before) converges at velocity Verlet's damped order, 1
  // (the normal dashpot, which sets the Coulomb limit, sees the half-step
  // velocity), once dt is below ~t_c/100: the successive differences of beta
  // at t_c/112, /224, /448, /896 halve (band as everywhere). Coarser steps are
  // pre-asymptotic: at the paper's t_c/14 beta is off by ~0.012 (docs/model.md
  // "Friction"). Each beta is averaged over 32 phases of the contact onset on
  // the step grid, as the restitution tests do.
  auto beta = [](double dt_over_tc, double gap) {
    System s = grain_under_fixed(1000.0, gap);
    const double R = 0.5 * s.contact.d;
    const double t_c = contact::contact_time(1000.0, s.contact.eta_of(Body::grain, Body::fixed), s.m);
    s.p.vz[0] = 1.0;
    s.p.vx[0] = 0.5;
    auto engine = engine_for<TestType>(s);
    const StepConfig cfg{dt_over_tc * t_c, 0.5};
    evaluate_forces(s, engine);
    bool touched = false;
    for (long long k = 0; k < 10000000; ++k) {
      velocity_verlet_step(s, engine, cfg);
      if (s.last.n_contacts) touched = true;
      if (touched && !s.last.n_contacts) break;
    }
    return (s.p.vx[0] + R * s.p.wy[0]) / 0.5;
  };
  const double t_c = 0.0993;  // ~ pi sqrt(m/k_n) for k_n = 1000: spreads the phases' gaps only
  auto phase_averaged = [&](double steps_per_tc) {
    double sum = 0.0;
    for (int k = 0; k < 32; ++k) sum += beta(1.0 / steps_per_tc, 1e-3 + t_c / steps_per_tc * (k + 0.5) / 32);
    return sum / 32;
  };
  const double b1 = phase_averaged(112), b2 = phase_averaged(224), b3 = phase_averaged(448), b4 = phase_averaged(896);
  const double d1 = b1 - b2, d2 = b2 - b3, d3 = b3 - b4;
  INFO("beta " << b1 << ", " << b2 << ", " << b3 << ", " << b4 << "; limit ~" << b4 - d3);
  CHECK(b4 > -1.0);  // less than a perfect reversal of the slip: the contact lost energy
  CHECK(b4 < 0.0);   // the slip reversed: the spring stored and returned tangential motion
  CHECK(std::log2(d1 / d2) == Approx(1.0).margin(test::order_band));
  CHECK(std::log2(d2 / d3) == Approx(1.0).margin(test::order_band));
}

TEST_CASE("methods other than velocity Verlet are refused with friction", "[friction]") {
  System s = grain_under_fixed(1000.0, 0.1);
  ReferenceEngine engine(EngineConfig{s.box, s.contact});
  for (const auto& m : methods()) {
    if (m.method == Method::velocity_verlet) continue;
    auto integ = make_integrator(m.method, StepConfig{1e-3, 0.5});
    INFO(m.name);
    CHECK_THROWS_WITH(integ->step(s, engine), Catch::Contains("cannot run with friction") &&
                                                  Catch::Contains("accepted with friction: velocity_verlet"));
  }
  CHECK_THROWS_WITH(parse_case("[contact]\nmu = 0.5\n[integrate]\nmethod = \"rk4\"\n", "case"),
                    Catch::Contains("integrate.method = \"rk4\" cannot run with contact.mu = 0.5"));
}

TEMPLATE_LIST_TEST_CASE("a pair's torques and forces change angular momentum only through the overlap", "[friction]",
                        test::EngineTypes) {
  // Two grains in contact, any overlap, velocities, spins and history: the
  // pair exerts F on j, -F on i, and tau = -R n x F_t on each (R = d/2 from
  // each centre to its contact point). About any origin,
  //   tau_i + tau_j + x_i x (-F) + x_j x F = -2R n x F_t + r n x F_t = -delta n x F_t,
  // (r = d - delta), so angular momentum is exact as delta -> 0 and changes at
  // -delta n x F_t otherwise (the same in LAMMPS' law); linear momentum is exact.
  // Round-off: a few eps of |x| |F|.
  rc::prop("torque identity", [] {
    auto table = contact::make_model(1.0, 1000.0, 0.88, false, {1.0, 0.0, 0.0});
    table.with_friction(*rc::gen::element(0.3, 0.5, 1.0), 2.0 / 7.0, *rc::gen::element(0.0, 5.0));
    auto u = [](double lo, double hi) {
      return lo + (hi - lo) * *rc::gen::inRange(0, 1000001) / 1e6;
    };
    Particles p;
    p.add(10.0 + u(-1, 1), 10.0 + u(-1, 1), 10.0 + u(-1, 1), Body::grain);
    double n[3] = {u(-1, 1), u(-1, 1), u(-1, 1)};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    RC_PRE(len > 0.1);
    const double r = 1.0 - u(1e-4, 0.05);
    for (double& c : n) c /= len;
    p.add(p.x[0] + r * n[0], p.y[0] + r * n[1], p.z[0] + r * n[2], Body::grain);
    for (std::size_t i = 0; i < 2; ++i) {
      p.vx[i] = u(-1, 1); p.vy[i] = u(-1, 1); p.vz[i] = u(-1, 1);
      p.wx[i] = u(-3, 3); p.wy[i] = u(-3, 3); p.wz[i] = u(-3, 3);
    }
    ContactHistory h, next;
    h.push_back(pair_key(0, 1), u(-0.01, 0.01), u(-0.01, 0.01), u(-0.01, 0.01));
    TestType engine(EngineConfig{Box{40.0, 40.0}, table});
    engine.compute_forces(p, h, next, 5e-3);
    RC_ASSERT(next.size() == 1u);
    const double F[3] = {p.fx[1], p.fy[1], p.fz[1]};
    const double Fn = F[0] * n[0] + F[1] * n[1] + F[2] * n[2];
    const double Ft[3] = {F[0] - Fn * n[0], F[1] - Fn * n[1], F[2] - Fn * n[2]};
    const double delta = 1.0 - r;
    const double expect[3] = {-delta * (n[1] * Ft[2] - n[2] * Ft[1]), -delta * (n[2] * Ft[0] - n[0] * Ft[2]),
                              -delta * (n[0] * Ft[1] - n[1] * Ft[0])};
    double L[3] = {p.tx[0] + p.tx[1], p.ty[0] + p.ty[1], p.tz[0] + p.tz[1]};
    for (std::size_t i = 0; i < 2; ++i) {
      L[0] += p.y[i] * p.fz[i] - p.z[i] * p.fy[i];
      L[1] += p.z[i] * p.fx[i] - p.x[i] * p.fz[i];
      L[2] += p.x[i] * p.fy[i] - p.y[i] * p.fx[i];
    }
    const double Fmag = std::sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
    const double tol = 64.0 * test::eps * 12.0 * Fmag;  // |x| <= 12: products of size 12 |F|, a few of them summed
    for (int c = 0; c < 3; ++c) RC_ASSERT(std::abs(L[c] - expect[c]) <= tol);
    RC_ASSERT(p.fx[0] + p.fx[1] == 0.0);  // Newton's third law, exactly
    RC_ASSERT(p.fy[0] + p.fy[1] == 0.0);
    RC_ASSERT(p.fz[0] + p.fz[1] == 0.0);
    // the tangential force is really there (not a vacuous identity)
    RC_ASSERT(std::sqrt(Ft[0] * Ft[0] + Ft[1] * Ft[1] + Ft[2] * Ft[2]) > 0.0);
  });
}
