// Grains of their own sizes (docs/model.md "Grains of many sizes"): every
// kind of pair has its own contact distance, reduced mass m_eff, reduced
// radius R_eff, dashpot eta and lever arms, on both engines; a collision of
// unequal grains conserves momentum and rebounds with the restitution of its
// own m_eff; equal spheres given as their own sizes give the bits of the
// uniform law's sums where the arithmetic is the same.
#include <catch2/catch.hpp>

#include <cmath>

#include "granref/contact/contact_law.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "support/engines.hpp"
#include "support/polydisperse.hpp"
#include "support/tolerances.hpp"

using namespace granref;

namespace {

// Grain A (R = 0.3), grain B (R = 0.7), a fixed sphere F (R = 0.5) and a
// top-plate member T (R = 0.5, plate mass M = 10), masses as R^3 for the
// grains, k_n = 1000, e = 0.88, friction mu = 0.5.
constexpr double R_A = 0.3, R_B = 0.7, R_F = 0.5, R_T = 0.5, M_plate = 10.0;
const double m_A = std::pow(R_A / 0.5, 3), m_B = std::pow(R_B / 0.5, 3);

System four_bodies(double gap_AB) {
  System s;
  s.box = Box{40.0, 40.0};
  s.m = 1.0;
  s.contact = contact::make_model(1.0, 1000.0, 0.88, false, {1.0, 0.0, 1.0 / M_plate});
  s.contact.with_friction(0.5, 2.0 / 7.0, 0.0);
  // A at the origin of its row; B along x at R_A + R_B - gap (overlapping when gap < 0)
  s.p.add(10.0, 10.0, 5.0, Body::grain);
  s.p.add(10.0 + R_A + R_B - gap_AB, 10.0, 5.0, Body::grain);
  s.p.add(20.0, 10.0, 5.0, Body::fixed);
  s.p.add(30.0, 10.0, 5.0, Body::top_plate);
  s.n_grains = 2;
  s.bottom_begin = 2;
  s.bottom_end = 3;
  give_own_sizes(s, {R_A, R_B, R_F, R_T}, {m_A, m_B, 1.0, 1.0});
  return s;
}

// |x - y| within k ulps of |y|: a few correctly rounded operations apart.
bool ulps(double x, double y, double k) { return std::abs(x - y) <= k * test::eps * std::abs(y); }

}  // namespace

TEST_CASE("every kind of pair has its own m_eff, eta and R_eff", "[polydisperse]") {
  const System s = four_bodies(0.01);
  const auto& model = s.contact;
  const double zeta = contact::damping_ratio(0.88), k_n = 1000.0;
  struct Expect { std::size_t i, j; double m_eff, R_eff; };
  // m_eff = 1 / (1/m_i + 1/m_j): two grains; a grain and an immovable sphere
  // (1/m = 0): the grain's mass; a grain and the top plate: m M / (m + M).
  // R_eff = R_i R_j / (R_i + R_j). Each is two or three correctly rounded
  // operations from the exact value: 4 ulps.
  for (const Expect& x : {Expect{0, 1, m_A * m_B / (m_A + m_B), R_A * R_B / (R_A + R_B)},
                          Expect{0, 2, m_A, R_A * R_F / (R_A + R_F)},
                          Expect{1, 3, m_B * M_plate / (m_B + M_plate), R_B * R_T / (R_B + R_T)}}) {
    INFO("pair (" << x.i << ", " << x.j << ")");
    const contact::PairConstants c = model.pair_constants(s.p, x.i, x.j);
    CHECK(ulps(c.m_eff, x.m_eff, 4));
    // restitution damping: eta = 2 zeta sqrt(m_eff k_n), so that the pair rebounds with e
    CHECK(ulps(c.eta, 2.0 * zeta * std::sqrt(x.m_eff * k_n), 8));
    CHECK(ulps(contact::restitution(k_n, c.eta, c.m_eff), 0.88, 64));
    using L = contact::Law<contact::Sizes::per_particle, contact::Normal::hooke, false, contact::Tangential::history, false>;
    const L::Inputs in = L::inputs(model, c, s.p, x.i, x.j);
    CHECK(in.R_i == s.p.radius[x.i]);
    CHECK(in.R_j == s.p.radius[x.j]);
    CHECK(ulps(in.R_eff, x.R_eff, 4));
    // the contact distance is R_i + R_j
    const auto geometry = L::geometry(model, s.p);
    CHECK(geometry.distance(x.i, x.j) == s.p.radius[x.i] + s.p.radius[x.j]);
  }
}

TEMPLATE_LIST_TEST_CASE("the tangential force acts at each sphere's own contact point", "[polydisperse]",
                        test::EngineTypes) {
  // A and B overlapping by 0.01, B sliding past A along y and both spinning:
  // the torque on each is r_c x F, r_c its contact point (R_A n from A's
  // centre, -R_B n from B's), F the force on it. With unequal radii the two
  // torques differ (on equal spheres they coincide).
  System s = four_bodies(0.01);
  s.p.vy[1] = 0.2;
  s.p.wz[0] = 1.0;
  s.p.wx[1] = -0.5;
  TestType engine(EngineConfig{s.box, s.contact});
  ContactHistory next;
  engine.compute_forces(s.p, s.history, next, 0.01);
  const double n[3] = {1.0, 0.0, 0.0};  // from A to B
  auto cross = [](const double a[3], const double b[3], double out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1]; out[1] = a[2] * b[0] - a[0] * b[2]; out[2] = a[0] * b[1] - a[1] * b[0];
  };
  const double F_B[3] = {s.p.fx[1], s.p.fy[1], s.p.fz[1]}, F_A[3] = {s.p.fx[0], s.p.fy[0], s.p.fz[0]};
  REQUIRE(std::hypot(F_B[1], F_B[2]) > 1e-6);  // a tangential force acts
  const double rA[3] = {R_A * n[0], R_A * n[1], R_A * n[2]}, rB[3] = {-R_B * n[0], -R_B * n[1], -R_B * n[2]};
  double tA[3], tB[3];
  cross(rA, F_A, tA);
  cross(rB, F_B, tB);
  // The normal part of F along n gives no torque; the tangential part's
  // torque is one multiplication and a cross product from the law's: 4 ulps
  // of the force.
  const double scale = std::hypot(F_B[0], F_B[1], F_B[2]);
  CHECK(std::abs(s.p.tx[0] - tA[0]) <= 4 * test::eps * scale);
  CHECK(std::abs(s.p.ty[0] - tA[1]) <= 4 * test::eps * scale);
  CHECK(std::abs(s.p.tz[0] - tA[2]) <= 4 * test::eps * scale);
  CHECK(std::abs(s.p.tx[1] - tB[0]) <= 4 * test::eps * scale);
  CHECK(std::abs(s.p.ty[1] - tB[1]) <= 4 * test::eps * scale);
  CHECK(std::abs(s.p.tz[1] - tB[2]) <= 4 * test::eps * scale);
  CHECK(std::abs(s.p.tz[1] / s.p.tz[0] - R_B / R_A) <= 1e-12);  // the lever arms' ratio
  // The surfaces' relative velocity is R_A w_A + R_B w_B (not d/2 (w_A + w_B)):
  // the history advanced by v_t dt with v_t = dv - v_n n - (R_A w_A + R_B w_B) x n.
  REQUIRE(next.size() == 1);
  const double wsum[3] = {R_A * 0.0 + R_B * -0.5, 0.0, R_A * 1.0};
  double wxn[3];
  cross(wsum, n, wxn);
  const double vt_y = 0.2 - wxn[1], vt_z = 0.0 - wxn[2];
  CHECK(std::abs(next.xi[1] - 0.01 * vt_y) <= 4 * test::eps * 0.01 * std::abs(vt_y));
  CHECK(std::abs(next.xi[2] - 0.01 * vt_z) <= 4 * test::eps * 0.01 * std::abs(vt_z) + 1e-300);
}

TEMPLATE_LIST_TEST_CASE("a collision of unequal grains conserves momentum and rebounds with e", "[polydisperse]",
                        test::EngineTypes) {
  // A (m_A) and B (m_B = 12.7 m_A) head on, frictionless, from a gap of 0.05.
  // Momentum is conserved pair by pair up to round-off. The restitution of
  // the discrete collision follows the modified equation of the half-step
  // dashpot, (m_eff - eta dt/2) a = -k_n delta - eta v (docs/design.md
  // "Integrator"), within the jitter of where contact starts and ends
  // between steps, eta dt / m_eff: a wrong m_eff in eta or in a kick moves
  // it by far more.
  System s = four_bodies(-0.05);
  s.contact.with_friction(0.0, 2.0 / 7.0, 0.0);
  s.p.vx[0] = 1.0;
  s.p.vx[1] = -0.3;
  const double p0 = m_A * s.p.vx[0] + m_B * s.p.vx[1], v_rel0 = s.p.vx[1] - s.p.vx[0];
  const contact::PairConstants c = s.contact.pair_constants(s.p, 0, 1);
  const double t_c = contact::contact_time(1000.0, c.eta, c.m_eff), dt = t_c / 200.0;
  TestType engine(EngineConfig{s.box, s.contact});
  evaluate_forces(s, engine);
  const StepConfig cfg{dt, 0.5};
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    velocity_verlet_step(s, engine, cfg);
    touched = touched || s.last.n_contacts > 0;
    if (touched && s.last.n_contacts == 0) break;
  }
  REQUIRE(touched);
  REQUIRE(s.last.n_contacts == 0);
  const double p1 = m_A * s.p.vx[0] + m_B * s.p.vx[1];
  CHECK(std::abs(p1 - p0) <= 1e4 * test::eps * std::abs(m_B * 0.3));  // ~1e3 steps of a few roundings each
  const double e_measured = (s.p.vx[1] - s.p.vx[0]) / -v_rel0;
  const double e_modified = contact::restitution(1000.0, c.eta, c.m_eff - 0.5 * c.eta * dt);
  INFO("e measured " << e_measured << ", modified equation " << e_modified << ", jitter bound " << c.eta * dt / c.m_eff);
  CHECK(std::abs(e_measured - e_modified) <= c.eta * dt / c.m_eff);
}
