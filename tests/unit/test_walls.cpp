// Flat walls and gravity (engine/walls.hpp, docs/model.md "Walls and
// gravity"), on both engines: a grain's constants against a wall, a sphere
// sliding on a floor reaching rolling at 5/7 of its speed at t = 2 v0 / (7 mu
// g), a rolling sphere braked by the rolling slider at (5/7) mu_r g, and the
// energy ledger with gravity and a floor holding velocity Verlet's identity.
#include <catch2/catch.hpp>

#include <cmath>

#include "granref/contact/contact_law.hpp"
#include "granref/engine/walls.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/observe/ledger.hpp"
#include "support/engines.hpp"
#include "support/tolerances.hpp"

using namespace granref;

namespace {

// One grain of radius R and mass m resting on a floor at z = 0 under gravity
// g along -z: at the overlap m g / k_n its spring carries its weight, so f_n
// = m g from the first step (no normal oscillation). Friction mu with k_t =
// 2/7 k_n and tangential damping gamma_t; rolling sds with mu_r if > 0.
System grain_on_floor(double R, double m, double g, double mu, double gamma_t, double mu_r) {
  const double k_n = 1000.0;
  System s;
  s.box = Box{20.0, 20.0};
  s.m = m;
  s.contact = contact::make_model(2.0 * R, k_n, 0.5, false, {1.0 / m, 0.0, 0.0});
  s.contact.with_friction(mu, 2.0 / 7.0, gamma_t);
  if (mu_r > 0) s.contact.with_rolling(mu_r, 0.0, 0.0);
  s.p.add(10.0, 10.0, R - m * g / k_n, Body::grain);
  s.n_grains = s.bottom_begin = s.bottom_end = 1;
  s.scene = SceneKind::collision;
  give_own_sizes(s, {R}, {m});
  give_walls(s, {Wall{0.0, +1}});
  s.gravity[2] = -g;
  return s;
}

}  // namespace

TEST_CASE("a grain against a wall has the wall's infinite radius and mass", "[walls]") {
  // m_eff = m, R_eff = R, the contact distance R, the lever arm R on the grain
  System s = grain_on_floor(0.4, 0.3, 1.0, 0.5, 0.0, 0.0);
  const contact::PairConstants c = s.contact.wall_constants(s.p, 0);
  CHECK(c.m_eff == 0.3);  // 1 / (1/m + 0) is two roundings from m: here exact
  CHECK(c.eta == Approx(2.0 * contact::damping_ratio(0.5) * std::sqrt(0.3 * 1000.0)).epsilon(4 * test::eps));
  using L = contact::Law<contact::Sizes::per_particle, contact::Normal::hooke, false, contact::Tangential::history, false>;
  const L::Inputs in = L::wall_inputs(s.contact, c, 0.4, 0, 0);
  CHECK(in.R_i == 0.4);
  CHECK(in.R_j == 0.0);
  CHECK(in.R_eff == 0.4);
  // A box periodic in z cannot have a wall.
  System gas = s;
  gas.box.Lz = 20.0;
  CHECK_THROWS_WITH(give_walls(gas, {Wall{0.0, +1}}), Catch::Contains("periodic in z"));
}

TEMPLATE_LIST_TEST_CASE("a sphere sliding on a floor rolls at 5/7 of its speed from t = 2 v0 / (7 mu g)", "[walls]",
                        test::EngineTypes) {
  // Sliding, the floor's Coulomb force mu m g slows the centre (dv/dt = -mu g)
  // and spins the sphere up (dw/dt = mu m g R / I = 5 mu g / (2 R)) until its
  // contact point stops, v = R w: at t = 2 v0 / (7 mu g), v = 5 v0 / 7. The
  // forces are constant while it slides (f_n = m g exactly at rest in z), so
  // velocity Verlet follows them exactly; sliding stops at the first step whose
  // half-step slip velocity is no longer forward: the end is found within one
  // step. The new contact's spring first loads, its force ramping to mu m g
  // in t_load = mu m g / (k_t v0): the evolution starts t_load / 2 late, so
  // |t - (t_r + t_load / 2)| <= dt. The end speed is 5 v0 / 7 whatever the
  // force's history (the angular momentum about the contact point, m v R +
  // I w, is conserved: friction acts there, gravity and f_n through it), so v
  // is within the one step's change mu g dt.
  const double R = 0.5, m = 1.0, g = 1.0, mu = 0.5, v0 = 1.0, dt = 1e-3;
  const double t_load = mu * m * g / (2.0 / 7.0 * 1000.0 * v0);
  System s = grain_on_floor(R, m, g, mu, 0.0, 0.0);
  s.p.vx[0] = v0;
  TestType engine(EngineConfig{s.box, s.contact});
  evaluate_forces(s, engine);
  const StepConfig cfg{dt, 0.1};
  double t_roll = -1.0, v_roll = 0.0;
  bool slid = false;
  for (int k = 0; k < 100000 && t_roll < 0; ++k) {
    velocity_verlet_step(s, engine, cfg);
    REQUIRE(s.last.n_contacts == 1);
    if (s.last.n_sliding > 0) slid = true;
    else if (slid) { t_roll = s.t; v_roll = s.p.vx[0]; }
  }
  REQUIRE(slid);
  const double t_r = 2.0 * v0 / (7.0 * mu * g) + 0.5 * t_load;
  INFO("rolling from t = " << t_roll << " at v = " << v_roll << "; closed form t = " << t_r << ", v = " << 5.0 / 7.0 * v0);
  CHECK(std::abs(t_roll - t_r) <= dt);
  CHECK(std::abs(v_roll - 5.0 / 7.0 * v0) <= mu * g * dt);
  CHECK(std::abs(s.p.wy[0] * R - v_roll) <= 2.5 * mu * g * dt);  // the spin's own constant rate, 5 mu g/(2R), times R dt
}

TEMPLATE_LIST_TEST_CASE("a sphere rolling on a floor is braked by the rolling slider at (5/7) mu_r g", "[walls]",
                        test::EngineTypes) {
  // Rolling without slip (v = R w), the rolling slider's torque mu_r R f_n
  // (R_eff = R against a wall, f_n = m g) acts with the tangential force that
  // keeps the contact from slipping: (m + I / R^2) dv/dt = -mu_r f_n, i.e.
  // dv/dt = -(5/7) mu_r g. The slider reaches its limit within k_r's first
  // 1e-3 of time; the tangential spring's step response decays with its
  // damping ratio 1/2 as exp(-omega t / 2), omega = sqrt(k_n / m) = 31.6, so
  // from t = 2 on the forces are constant to 1e-13 and velocity Verlet follows
  // them exactly: the slope between t = 2 and t = 6 to 1e-9.
  const double R = 0.5, m = 1.0, g = 1.0, mu_r = 0.1, v0 = 1.0, dt = 1e-3;
  // The sticking tangential oscillation: the slip coordinate's mass m_t =
  // 2m/7 (1/m + R^2/I), stiffness k_t = 2/7 k_n, so omega = sqrt(k_n / m);
  // its dashpot m_eff gamma_t = m gamma_t: damping ratio 7 gamma_t sqrt(m) /
  // (4 sqrt(k_n)), 1/2 at gamma_t = (2/7) sqrt(k_n / m).
  System s = grain_on_floor(R, m, g, 0.5, 2.0 / 7.0 * std::sqrt(1000.0 / m), mu_r);
  s.p.vx[0] = v0;
  s.p.wy[0] = v0 / R;
  TestType engine(EngineConfig{s.box, s.contact});
  evaluate_forces(s, engine);
  const StepConfig cfg{dt, 0.1};
  auto run_to = [&](double t) { while (s.t < t - 0.5 * dt) velocity_verlet_step(s, engine, cfg); };
  run_to(2.0);
  const double v1 = s.p.vx[0];
  run_to(6.0);
  const double v2 = s.p.vx[0];
  const double slope = (v2 - v1) / 4.0, expected = -5.0 / 7.0 * mu_r * g;
  INFO("dv/dt " << slope << ", closed form " << expected);
  CHECK(std::abs(slope - expected) <= 1e-9);
  CHECK(std::abs(s.p.wy[0] * R - v2) <= 1e-9);  // still rolling
}

TEMPLATE_LIST_TEST_CASE("the ledger holds velocity Verlet's identity with gravity and a floor", "[walls][ledger]",
                        test::EngineTypes) {
  // A grain dropped on a floor, bouncing (e = 0.5) and sliding: with gravity's
  // potential in E_total the residual is velocity Verlet's telescoping
  // dt^2 (|F(t)|^2 - |F(0)|^2) / (8 m) of the whole force (gravity included)
  // and its spin's dt^2 (|tau(t)|^2 - |tau(0)|^2) / (8 I), to round-off of the
  // energies (1e-12 of m g h summed over 2e4 steps).
  const double R = 0.5, m = 1.0, g = 1.0, dt = 1e-3;
  System s = grain_on_floor(R, m, g, 0.5, 2.0, 0.0);
  s.p.z[0] = 3.0;
  s.p.vx[0] = 0.5;
  s.p.wx[0] = 2.0;
  TestType engine(EngineConfig{s.box, s.contact});
  evaluate_forces(s, engine);
  reset_ledger(s);
  auto telescope = [&] {
    const double F2 = s.p.fx[0] * s.p.fx[0] + s.p.fy[0] * s.p.fy[0] + s.p.fz[0] * s.p.fz[0];
    const double T2 = s.p.tx[0] * s.p.tx[0] + s.p.ty[0] * s.p.ty[0] + s.p.tz[0] * s.p.tz[0];
    return dt * dt * (F2 / (8.0 * m) + T2 / (8.0 * inertia_of(s, 0)));
  };
  const double at0 = telescope();
  const StepConfig cfg{dt, 0.1};
  std::size_t touched = 0;
  for (int k = 0; k < 20000; ++k) {
    velocity_verlet_step(s, engine, cfg);
    touched += s.last.n_contacts;
  }
  REQUIRE(touched > 100);  // it bounced and came to rest on the floor
  const Ledger l = ledger(s);
  CHECK(l.U_gravity == Approx(-m * -g * s.p.z[0]));
  CHECK(l.D > 0.5 * m * g * 2.0);  // most of the drop's energy was dissipated
  CHECK(std::abs(l.residual - (telescope() - at0)) <= 1e-12 * m * g * 3.0 * 20.0);
}
