// Behaviours that other tests hold only indirectly (through a cross-code
// comparison or a closed ledger), pinned here each by a test whose answer
// depends on that behaviour alone, so that a fault shows where it is:
//  - the top plate's equation of motion, in x (the drive spring) and in z
//    (the pressure) separately, against velocity Verlet's exact discrete
//    solutions, so that a 1% error in M in one direction fails;
//  - the pressure's work: exact for the constant pressure force;
//  - the spin-up of a free sphere under a known torque: I alone;
//  - the Coulomb cut with tangential damping on returns exactly mu f_n;
//  - each engine's torques on both spheres of a pair, and the history it
//    carries from step to step, against the law's closed form;
//  - the constants of the normal law and of the scene, to 1e-4: k_n from a
//    static overlap, k_n / m_eff from the undamped contact's duration, the
//    plates' z shifts against the uniform law, the prepared pile's balance.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "granref/contact/tangential_history.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/observe/ledger.hpp"
#include "granref/scene/binary_collision.hpp"
#include "granref/scene/plate.hpp"
#include "support/engines.hpp"
#include "support/scenes.hpp"

using namespace granref;

namespace {

// A top plate of four members alone (no grains, nothing to touch), mass M,
// its spring end at rest length, pressure force P downward.
System plate_alone(double M, double P_force, double k_m, double V_d) {
  System s;
  s.box = Box{10.0, 10.0};
  s.m = 1.0;
  s.contact = contact::make_model(1.0, 1000.0, 0.88, false, {1.0, 0.0, 1.0 / M});
  for (int k = 0; k < 4; ++k) s.p.add(2.0 * k, 1.0, 5.0, Body::top_plate);
  s.n_grains = 0;
  s.bottom_begin = s.bottom_end = 0;
  TopPlate& T = s.top;
  T.present = true;
  T.M = M;
  T.begin = 0;
  T.end = 4;
  T.X = 3.0;
  T.Z = 5.0;
  for (int k = 0; k < 4; ++k) { T.ox.push_back(2.0 * k - 3.0); T.oy.push_back(1.0); T.oz.push_back(0.0); }
  s.pressure_force = P_force;
  s.k_m = k_m;
  s.V_d = V_d;
  s.X_end = T.X;
  return s;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("the top plate moves by F/M in x and in z, each against its exact discrete solution",
                        "[pinned]", test::EngineTypes) {
  // x: M X'' = -k_m (X - X_end0 - V_d t), X(0) = X_end0, V(0) = 0. The drive's
  // line X_end0 + V_d t solves velocity Verlet's recursion exactly (no force
  // on it), and the rest is its harmonic oscillator: with cos(w dt) = 1 -
  // (omega dt)^2 / 2 and the first step x_1 = -V_d dt, x_n = -(V_d dt /
  // sin(w)) sin(w n), w the discrete angle per step. z: M Z'' = -P, a
  // constant force: the parabola is exact. Both to round-off, so that M wrong
  // by 1% in one direction misses by ~1e-2 of the motion.
  const double M = 100.0, P = 40.0, k_m = 1.0, V_d = 0.01, dt = 5e-3;
  System s = plate_alone(M, P, k_m, V_d);
  TestType engine(EngineConfig{s.box, s.contact});
  const StepConfig cfg{dt, 0.1};
  evaluate_forces(s, engine);
  const double X0 = s.top.X, Z0 = s.top.Z, omega = std::sqrt(k_m / M);
  // the discrete angle per step: cos w = 1 - (omega dt)^2 / 2, i.e. sin(w / 2) = omega dt / 2 (acos near 1
  // would lose 9 digits)
  const double w = 2.0 * std::asin(0.5 * omega * dt);
  const long long n = 20000;  // t = 100: the oscillation's 1.6 periods
  for (long long k = 1; k <= n; ++k) {
    velocity_verlet_step(s, engine, cfg);
    if (k % 1000) continue;
    const double t = double(k) * dt;
    const double x_exact = X0 + V_d * t - V_d * dt / std::sin(w) * std::sin(w * double(k));
    const double z_exact = Z0 - 0.5 * (P / M) * t * t;
    INFO("step " << k);
    // round-off: a few ulps of the coordinate per step, accumulated over k steps
    const double ulps = 4.0 * double(k) * 2.2e-16;
    INFO("X error " << s.top.X - x_exact << ", Z error " << s.top.Z - z_exact);
    REQUIRE(std::abs(s.top.X - x_exact) <= ulps * (std::abs(X0) + V_d * t));
    REQUIRE(std::abs(s.top.Z - z_exact) <= ulps * (std::abs(Z0) + 0.5 * (P / M) * t * t));
    REQUIRE(s.top.VZ == Approx(-(P / M) * t).epsilon(1e-12));
  }
}

TEST_CASE("the pressure's work is exactly -p Lx Ly dZ and the ledger closes to velocity Verlet's own term",
          "[pinned][ledger]") {
  const double M = 100.0, P = 40.0, dt = 5e-3;
  System s = plate_alone(M, P, 0.0, 0.0);  // no spring: the pressure alone
  ReferenceEngine engine(EngineConfig{s.box, s.contact});
  evaluate_forces(s, engine);
  reset_ledger(s);
  const Ledger l0 = ledger(s);
  for (int k = 0; k < 4000; ++k) velocity_verlet_step(s, engine, {dt, 0.1});
  const Ledger l1 = ledger(s);
  // A constant force's work over velocity Verlet's step is exactly F dZ, and K
  // gains exactly that (the parabola is exact): nothing else is on the books.
  CHECK(l1.U_pressure - l0.U_pressure == Approx(P * (s.top.Z - 5.0)).epsilon(1e-12));
  CHECK(l1.K_plate - l0.K_plate == Approx(-(l1.U_pressure - l0.U_pressure)).epsilon(1e-10));
  CHECK(std::abs(l1.residual) <= 1e-10 * l1.K_plate);
}

TEST_CASE("a free sphere spins up under a known torque at tau / I", "[pinned][friction]") {
  // One grain, nothing to touch, an external torque tau about z: w(t) = tau t / I
  // exactly (a constant torque, integrated exactly by velocity Verlet), with
  // I = m d^2 / 10 the solid sphere's. A 1% error in I misses by 1e-2.
  BinaryCollisionSpec spec;
  spec.speed = 0.0;
  spec.gap = 10.0;  // the second sphere far away
  spec.mu = 0.5;    // spins are integrated with friction on
  System s = binary_collision(spec);
  const double tau = 0.3;
  s.external_forces = [tau](System& q) { q.p.tz[0] += tau; };
  ReferenceEngine engine(EngineConfig{s.box, s.contact});
  evaluate_forces(s, engine);
  const double dt = 5e-3;
  for (int k = 0; k < 1000; ++k) velocity_verlet_step(s, engine, {dt, 0.1});
  CHECK(s.p.wz[0] == Approx(tau * 1000 * dt / (0.1 * s.m * spec.d * spec.d)).epsilon(1e-12));
  CHECK(s.p.wz[1] == Approx(0.0).margin(1e-15));  // the other sphere feels nothing
}

TEST_CASE("the Coulomb cut with tangential damping returns exactly mu f_n in every component", "[pinned][friction]") {
  // Sliding with gamma_t > 0: the cut resets xi so that -k_t xi - m_eff
  // gamma_t v_t is the cut force (mu f_n along the trial force). Evaluated again
  // from that xi with the same v_t and no advance (dt = 0), the law must give
  // the same force, component by component, and it must be at the limit.
  const contact::TangentialParams t{0.5, 285.7142857142857, 20.0};
  const double n[3] = {0.0, 0.6, 0.8}, dv[3] = {0.7, -0.2, 0.1}, wsum[3] = {0.3, 0.0, -0.4};
  const double v_n = dv[0] * n[0] + dv[1] * n[1] + dv[2] * n[2];
  const double f_n = 2.0, m_eff = 0.5, xi0[3] = {0.02, 0.01, -0.0075};
  const contact::TangentialResult a = contact::tangential_history(t, n, dv, v_n, wsum, f_n, m_eff, xi0, 5e-3);
  REQUIRE(a.sliding);
  CHECK(std::sqrt(a.Fx * a.Fx + a.Fy * a.Fy + a.Fz * a.Fz) == Approx(t.mu * f_n).epsilon(1e-14));
  const contact::TangentialResult b = contact::tangential_history(t, n, dv, v_n, wsum, f_n, m_eff, a.xi, 0.0);
  CHECK(b.Fx == Approx(a.Fx).epsilon(1e-13));
  CHECK(b.Fy == Approx(a.Fy).epsilon(1e-13));
  CHECK(b.Fz == Approx(a.Fz).epsilon(1e-13));
}

TEMPLATE_LIST_TEST_CASE("each engine puts the tangential torque on both spheres and carries the history itself",
                        "[pinned][friction]", test::EngineTypes) {
  // Two grains along +z, overlap delta, grain 1 moving at +u along x, held in
  // place (positions fixed): v_t = u x for j = 1 relative to i = 0, so the
  // history advanced by the engine is xi_k = u k dt x (sticking: k_t xi below
  // mu f_n) and F_t on j = -k_t xi. Torque on each sphere: -R n x F_t =
  // -R z x (-k_t xi x) = +R k_t xi y, the same on both (equal radii). Every
  // quantity from this engine alone, against the closed form.
  BinaryCollisionSpec spec;
  spec.direction = {0.0, 0.0, 1.0};
  spec.speed = 0.0;
  spec.gap = -0.01;
  spec.mu = 0.5;
  System s = binary_collision(spec);
  const double u = 0.01, dt = 1e-3;
  s.p.vx[0] = 0.0;
  s.p.vx[1] = u;
  s.p.vz[0] = s.p.vz[1] = 0.0;
  TestType engine(EngineConfig{s.box, s.contact});
  const double k_t = s.contact.tangential.k_t, R = 0.5 * spec.d;
  ContactHistory h, next;
  for (int k = 1; k <= 50; ++k) {
    engine.compute_forces(s.p, h, next, dt);
    std::swap(h, next);
    REQUIRE(h.size() == 1);
    const double xi = u * k * dt;
    INFO("step " << k);
    REQUIRE(h.xi[0] == Approx(xi).epsilon(1e-12));
    REQUIRE(std::abs(h.xi[1]) < 1e-18);
    REQUIRE(s.p.fx[1] == Approx(-k_t * xi).epsilon(1e-12));
    REQUIRE(s.p.ty[0] == Approx(R * k_t * xi).epsilon(1e-12));
    REQUIRE(s.p.ty[1] == Approx(R * k_t * xi).epsilon(1e-12));
  }
}

TEMPLATE_LIST_TEST_CASE("k_n from a static overlap and k_n / m_eff from the undamped contact, to 1e-4", "[pinned]",
                        test::EngineTypes) {
  SECTION("a sphere pressed by F0 on a fixed one settles at delta = F0 / k_n") {
    BinaryCollisionSpec spec;
    spec.against_plate = true;
    spec.direction = {0.0, 0.0, 1.0};
    spec.speed = 0.0;
    spec.e = 0.3;  // strongly damped: the transient decays as exp(-zeta omega t), zeta = 0.36
    System s = binary_collision(spec);
    const double F0 = 2.0;
    s.external_forces = [F0](System& q) { q.p.fz[0] += F0; };
    TestType engine(EngineConfig{s.box, s.contact});
    evaluate_forces(s, engine);
    for (int k = 0; k < 20000; ++k) velocity_verlet_step(s, engine, {1e-3, 0.5});  // 230 damping times
    const double delta = spec.d - (s.p.z[1] - s.p.z[0]);
    CHECK(F0 / delta == Approx(spec.k_n).epsilon(1e-4));
  }
  SECTION("an undamped grain-grain contact lasts pi sqrt(m_eff / k_n)") {
    BinaryCollisionSpec spec;
    spec.e = 1.0;  // eta = 0
    spec.speed = 0.1;
    const double t_c = M_PI * std::sqrt(0.5 / spec.k_n), dt = t_c / 40000;
    spec.gap = 0.5 * spec.speed * dt;
    System s = binary_collision(spec);
    TestType engine(EngineConfig{s.box, s.contact});
    evaluate_forces(s, engine);
    long long in_contact = 0;
    bool touched = false;
    for (long long k = 0; k < 200000; ++k) {
      velocity_verlet_step(s, engine, {dt, 0.5});
      double gap = 0;
      pair_normal_speed(s, spec.d, gap);
      if (gap < 0) { touched = true; ++in_contact; }
      else if (touched) break;
    }
    // the count is t_c / dt to within 2 steps (5e-5 of t_c here); velocity
    // Verlet's period error (omega dt)^2 / 24 is 3e-10
    CHECK(double(in_contact) * dt == Approx(t_c).epsilon(1e-4));
  }
}

TEST_CASE("the plates' z shifts fill [0, roughness] uniformly, and the prepared pile carries the pressure",
          "[pinned][plates]") {
  // 100 shifts uniform in [0, r]: the smallest and largest within r ln(1000)/100
  // of the ends (each misses that with probability 1e-3) and the mean within 4
  // standard errors r / sqrt(12 n) of r/2, over four plates.
  for (std::uint64_t stream = 0; stream < 4; ++stream) {
    PlateSpec spec;
    spec.seed = 7;
    spec.stream = stream;
    const PlateLayout p = make_tight_plate(spec);
    const double r = spec.roughness, n = double(p.s.size());
    const double lo = *std::min_element(p.s.begin(), p.s.end()), hi = *std::max_element(p.s.begin(), p.s.end());
    double mean = 0;
    for (double x : p.s) mean += x / n;
    INFO("plate " << stream << ": min " << lo << ", max " << hi << ", mean " << mean);
    CHECK(lo >= 0.0);
    CHECK(hi <= r);
    CHECK(lo <= r * std::log(1000.0) / n);
    CHECK(hi >= r - r * std::log(1000.0) / n);
    CHECK(std::abs(mean - 0.5 * r) <= 4.0 * r / std::sqrt(12.0 * n));
  }
  // The prepared pile at rest: the contacts push the top plate up with p Lx Ly
  // (the preparation stops when they carry it to 0.1%).
  const Params P = test::small_cell(160);
  const System s = test::prepared<CellListEngine>(P);
  const double load = P.scene.pressure * P.scene.Lx * P.scene.Ly;
  CHECK(std::abs(s.top.FZ_contact - load) <= 1e-3 * load);
}
