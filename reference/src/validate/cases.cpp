// The verification cases of `granref validate` (docs/validation-of-other-codes.md):
// each builds a state, lets the code under test advance it, and scores the
// result against an analytic answer or granref's reference engine.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include <fmt/format.h>

#include "granref/contact/hertz.hpp"
#include "granref/contact/spring_dashpot.hpp"
#include "granref/core/random.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/lammps_export.hpp"
#include "granref/scene/binary_collision.hpp"
#include "granref/scene/packing.hpp"
#include "granref/protocol/prepare.hpp"
#include "granref/scene/stick_slip.hpp"
#include "granref/validate/hertz_impact.hpp"
#include "granref/validate/stick_slip_case.hpp"
#include "granref/validate/validate.hpp"
#include "case_chung_ooi.hpp"
#include "case_cooling.hpp"

namespace granref::validation {

bool Check::pass() const {
  return std::isfinite(measured) && std::isfinite(tolerance) && std::abs(deviation()) <= tolerance;
}

bool CaseResult::fails() const { return !pass() && not_run.empty(); }

bool CaseResult::pass() const {
  return error.empty() && !checks.empty() &&
         std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.pass(); });
}

namespace {

// granref's reference engine: the expected discrete-time trajectory.
System reference_trajectory(const System& s0, const Params& P, long long steps) {
  return advance_on_engine("reference", s0, P, steps);
}

// -v_n(after) / v_n(before) of a two-sphere state, each along its own line of centres.
double restitution_between(const System& before, const System& after) {
  double gap0 = 0.0, gap1 = 0.0;
  const double v0 = pair_normal_speed(before, before.contact.d, gap0);
  const double v1 = pair_normal_speed(after, after.contact.d, gap1);
  if (!(gap1 > 0.0)) throw std::runtime_error(fmt::format("the spheres are still in contact at the end (gap {:.3g})", gap1));
  return -v1 / v0;
}

// A head-on collision's restitution, steps from s0, on granref's reference
// engine (e_ref) and on the code (e_got, its work files in dir/v<v>).
struct Restitutions {
  double e_ref, e_got;
};
Restitutions impact_restitutions(const System& s0, const Params& P, long long steps, Code& code,
                                 const std::string& dir, double v) {
  const System expected = reference_trajectory(s0, P, steps);
  const System got = code.advance(s0, P, steps, (std::filesystem::path(dir) / fmt::format("v{}", v)).string());
  return {restitution_between(s0, expected), restitution_between(s0, got)};
}

// Normal impacts of a grain on a grain or on a fixed sphere at several speeds;
// with clamp the normal force is never attractive (contact.clamp = true).
CaseResult normal_impact(const std::string& name, bool against_fixed, Code& code, const std::string& dir,
                         bool clamp = false) {
  CaseResult r{name, {}, {}, {}};
  Params P;
  P.contact.mu = 0.0;
  P.contact.clamp = clamp;
  if (clamp) {
    // Clamping moves e by O(zeta^2), the tolerance is O(zeta omega dt): at
    // e = 0.88 and dt = 5e-3 an unclamped code would pass (0.883 against
    // 0.880, tolerance 0.036). At e = 0.5 the clamp gives e_c = 0.550, and at
    // dt = 5e-4 (140 steps a contact) the tolerance is 0.019 grain-grain.
    P.contact.e = 0.5;
    P.integrate.dt = 5e-4;
  }
  // The law is scale-free (linear spring and dashpot): e depends on where in
  // a step the contact begins, not on the speed; each speed gets another phase.
  const double speeds[3] = {0.01, 0.1, 1.0}, phases[3] = {0.11, 0.47, 0.83};
  for (int k = 0; k < 3; ++k) {
    const double speed = speeds[k];
    BinaryCollisionSpec spec;
    spec.k_n = P.contact.k_n;
    spec.e = P.contact.e;
    spec.against_plate = against_fixed;
    spec.clamp = clamp;
    spec.speed = speed;
    // In the code's own damping convention: with one gamma_n (LAMMPS) a grain
    // on a fixed sphere has eta = m gamma_n, twice the grain-grain eta, and
    // rebounds with the e that law gives, which is what it is scored against.
    spec.damping = code.damping_convention();
    const double dt = P.integrate.dt;
    spec.gap = phases[k] * speed * dt;  // contact begins inside the first step, at this phase of it
    const System s0 = binary_collision(spec);
    const Body partner = against_fixed ? Body::fixed : Body::grain;
    const double eta = s0.contact.eta_of(Body::grain, partner), m_eff = s0.contact.m_eff_of(Body::grain, partner);
    const double t_c = contact::contact_time(spec.k_n, eta, m_eff);
    const long long steps = 1 + (long long)std::ceil(3.0 * t_c / dt);  // the contact and two more of its length
    const auto [e_ref, e_got] = impact_restitutions(s0, P, steps, code, dir, speed);
    const bool own = spec.damping == contact::Damping::mass_velocity && against_fixed;
    // Unclamped, e itself (with per-pair eta); clamped, the contact ends
    // where k_n delta = eta v_n, before the overlap closes, and rebounds faster.
    const double e_law = clamp ? contact::restitution_clamped(spec.k_n, eta, m_eff)
                               : contact::restitution(spec.k_n, eta, m_eff);
    const std::string tol_basis =
        clamp ? "tolerance 2 eta dt / m_eff: the dashpot force jumps by eta v_n at the start of a contact, inside one "
                "step (eta dt / m_eff of e); the clamped force falls to 0 continuously at the end, which the second "
                "eta dt / m_eff bounds with the scheme's own error over the contact"
              : "tolerance 2 eta dt / m_eff: the dashpot force jumps by eta v_n at the start and end of a contact, "
                "each inside one step";
    const std::string law = clamp ? "e_c = exp(-(beta/omega) (pi - atan(2 beta omega / (omega^2 - beta^2)))) of the "
                                    "clamped law (it ends where k_n delta = eta v_n)"
                                  : "e = exp(-pi beta / omega)";
    r.checks.push_back({fmt::format("e at v_n = {}", speed), e_law, e_got, 2.0 * eta * dt / m_eff,
                        own ? "the code's own law: one gamma_n (the grain-grain one) for every pair, so this pair's "
                              "eta = m gamma_n and " + law + " at it; " + tol_basis
                            : "the contact law's " + law + "; " + tol_basis});
    r.checks.push_back({fmt::format("e at v_n = {}, vs velocity Verlet", speed), e_ref, e_got, 1e-9,
                        "granref's reference engine from the same state at the same dt (velocity Verlet, dashpot on "
                        "the half-step velocity): the same arithmetic, so round-off only"});
  }
  return r;
}

// Two grains head-on with Silbert's model H (contact.normal = hertz) at
// several speeds: the restitution against the continuous law's, which rises
// as impacts slow (1 - e ~ v^(1/5) at weak damping), and against velocity
// Verlet. eta is the hooke eta of e = 0.88 at the grain-grain m_eff, in the
// code's damping convention (the same for a grain-grain pair in both).
CaseResult hertz_normal_impact(Code& code, const std::string& dir) {
  CaseResult r{"hertz_normal_impact", {}, {}, {}};
  Params P;
  P.contact.mu = 0.0;
  P.contact.normal = "hertz";
  const double speeds[3] = {0.01, 0.1, 1.0}, phases[3] = {0.83, 0.11, 0.47};
  for (int k = 0; k < 3; ++k) {
    const double v = speeds[k], dt = P.integrate.dt;
    BinaryCollisionSpec spec;
    spec.normal = contact::Normal::hertz;
    spec.k_n = P.contact.k_n;
    spec.e = P.contact.e;
    spec.speed = v;
    spec.damping = code.damping_convention();
    spec.gap = phases[k] * v * dt;  // contact begins inside the first step, at this phase of it
    const System s0 = binary_collision(spec);
    const double d = s0.contact.d;
    const double eta = s0.contact.eta_of(Body::grain, Body::grain), m_eff = s0.contact.m_eff_of(Body::grain, Body::grain);
    const double t_c = contact::hertz_contact_time(spec.k_n, d, m_eff, v);  // undamped: longer than the damped contact
    const long long steps = 1 + (long long)std::ceil(3.0 * t_c / dt);
    const auto [e_ref, e_got] = impact_restitutions(s0, P, steps, code, dir, v);
    // Where the contact begins and ends inside a step: velocity Verlet applies
    // the force of the step's end for the whole step, so each end misplaces
    // at most the force at an overlap of v dt for dt, sqrt(v dt / d) (k_n v dt
    // + eta v) dt, that is sqrt(v dt / d) (k_n dt + eta) dt / m_eff of e; and
    // the scheme's own error over the contact, (pi dt / t_c)^2.
    const double tol = 2.0 * std::sqrt(v * dt / d) * (spec.k_n * dt + eta) * dt / m_eff + std::pow(M_PI * dt / t_c, 2);
    r.checks.push_back({fmt::format("e at v_n = {}", v), hertz_restitution(spec.k_n, eta, m_eff, d, v), e_got, tol,
                        "e of the continuous law m_eff delta'' = -sqrt(delta/d) (k_n delta + eta delta') (RK4 at "
                        "t_c / 2e5); tolerance 2 sqrt(v dt / d) (k_n dt + eta) dt / m_eff for where the contact "
                        "starts and ends inside a step, plus (pi dt / t_c)^2 for the scheme"});
    r.checks.push_back({fmt::format("e at v_n = {}, vs velocity Verlet", v), e_ref, e_got, 1e-9,
                        "granref's reference engine from the same state at the same dt: the same arithmetic, so "
                        "round-off only"});
  }
  return r;
}

// The oblique impacts' scene: a grain at -x of a fixed sphere moving +x at
// v_n, contact beginning at `phase` of the first step, restitution e, with
// friction (P.contact's mu, k_t, gamma_t) and one gamma_n (LAMMPS'
// convention, the grain-grain one): a code with a single damping coefficient
// runs this law exactly, so the cases test friction alone.
System grain_on_fixed_sphere(const Params& P, double v_n, double phase, double e, std::array<double, 3> v_extra = {},
                             std::array<double, 3> w0 = {}) {
  BinaryCollisionSpec spec;
  spec.k_n = P.contact.k_n;
  spec.e = e;
  spec.damping = contact::Damping::mass_velocity;
  spec.clamp = P.contact.clamp;
  spec.mu = P.contact.mu;
  spec.kt_over_kn = P.contact.kt_over_kn;
  spec.gamma_t = P.contact.gamma_t;
  spec.against_plate = true;
  spec.speed = v_n;
  spec.gap = phase * v_n * P.integrate.dt;
  spec.v_extra = v_extra;
  spec.w0 = w0;
  return binary_collision(spec);
}

// A spinning grain dropped head-on onto a fixed sphere, its contact point
// slipping at 5 v_n: gross sliding throughout the contact (sliding persists
// while the slip exceeds (7/2) mu (1 + e) v_n = 3.3 v_n, the most it can lose),
// so the Coulomb limit holds at every step and the impulses follow. With
// clamp the normal force is never attractive (contact.clamp = true: codes
// that always clamp, as Yade, run this one).
CaseResult oblique_impact_sliding(Code& code, const std::string& dir, bool clamp = false) {
  CaseResult r{clamp ? "oblique_impact_sliding_clamped" : "oblique_impact_sliding", {}, {}, {}};
  Params P;
  P.contact.mu = 0.5;
  P.contact.gamma_t = 0.0;
  P.contact.clamp = clamp;
  const double speeds[2] = {0.01, 0.1}, phases[2] = {0.29, 0.61};
  for (int k = 0; k < 2; ++k) {
    const double v_n = speeds[k], dt = P.integrate.dt;
    // contact point (at +R x, R = d/2 = 0.5) moves along +z at 5 v_n
    const System s0 = grain_on_fixed_sphere(P, v_n, phases[k], P.contact.e, {}, {0.0, -5.0 * v_n / 0.5, 0.0});
    const double d = s0.contact.d, m = s0.m, mu = P.contact.mu;
    const double eta = s0.contact.eta_of(Body::grain, Body::fixed);
    const double t_c = contact::contact_time(P.contact.k_n, eta, m);
    const double e_c = contact::restitution_clamped(P.contact.k_n, eta, m);
    const double e = std::exp(-0.5 * eta / m * t_c);  // the law's restitution against the fixed sphere (0.8345)
    const long long steps = 1 + (long long)std::ceil(3.0 * t_c / dt);
    const System expected = reference_trajectory(s0, P, steps);
    const System got = code.advance(s0, P, steps, (std::filesystem::path(dir) / fmt::format("v{}", v_n)).string());
    auto impulses = [&](const System& s) {  // per unit mass, along the initial normal (x) and tangent (z)
      return std::array<double, 3>{s.p.vx[0] - s0.p.vx[0], s.p.vz[0] - s0.p.vz[0], s.p.wy[0] - s0.p.wy[0]};
    };
    const auto g = impulses(got), x = impulses(expected);
    if (!(std::abs(g[0]) > 0.0 && std::abs(g[1]) > 0.0)) throw std::runtime_error("no impulse: the spheres did not meet");
    // The normal turns while the grain slides over the fixed sphere: by at
    // most theta = (tangential travel) / (centre distance) <= dv_t t_c / (0.9 d)
    // (overlaps < integrate.max_overlap = 0.1 d); the normal impulse then
    // leaks into the initial tangent by <= J_n theta = J_t theta / mu.
    // Unclamped, the attractive tail (impulse A) adds to J_t what it takes from J_n; clamped there is none.
    const double dv_t_max = mu * (clamp ? 1.0 + e_c : 1.0 + 2.0 * e_c - e) * v_n;
    const double theta = dv_t_max * t_c / (0.9 * d);
    // where the contact starts (and, unclamped, ends: the clamped force falls to 0 continuously) inside a step
    const double jump = (clamp ? 2.0 : 4.0) * eta * dt / (m * (1.0 + (clamp ? e_c : e)));
    r.checks.push_back(
        {fmt::format("|dv_t| / (mu |dv_n|) at v_n = {}", v_n), clamp ? 1.0 : 1.0 + 2.0 * (e_c - e) / (1.0 + e),
         std::abs(g[1]) / (mu * std::abs(g[0])), theta * (1.0 / mu + mu) + theta * theta + jump,
         clamp ? "Coulomb on the whole normal force, never attractive: J_t = mu J_n; tolerance: the normal's turn "
                 "theta (1/mu + mu) + theta^2, and 2 eta dt / (m (1 + e_c)) for where the contact starts"
               : "Coulomb on the whole normal force |f_n|: J_t = mu (J_n + 2 A), A = m (e_c - e) v_n the attractive "
                 "tail's impulse (e_c the restitution without it); tolerance: the normal's turn theta (1/mu + mu) + "
                 "theta^2, and 4 eta dt / (m (1 + e)) for where the contact starts and ends"});
    r.checks.push_back({fmt::format("dw d / (5 |dv_t|) at v_n = {}", v_n), 1.0, g[2] * d / (5.0 * std::abs(g[1])),
                        theta / mu + 0.5 * theta * theta,
                        "torque R |F_t| about y at every step, I = m d^2 / 10: dw = (5/d) J_t / m, and positive (friction "
                        "spins the grain toward rolling); tolerance: the normal's turn, theta / mu + theta^2 / 2"});
    double worst = 0.0, scale = 0.0;
    for (int c = 0; c < 3; ++c) { worst = std::max(worst, std::abs(g[c] - x[c])); scale = std::max(scale, std::abs(x[c])); }
    r.checks.push_back({fmt::format("dv_n, dv_t, dw vs velocity Verlet at v_n = {}", v_n), 0.0, worst / scale, 1e-9,
                        "granref's reference engine from the same state at the same dt (the same law, gran/hooke/"
                        "history's projection of the history): round-off only"});
  }
  return r;
}

// The slip of a grain's contact point on the fixed sphere (particle 1), along
// t = n x y (n from the grain to the sphere; the impacts move in the x-z plane).
double contact_point_slip(const System& s) {
  double nx = s.p.x[1] - s.p.x[0], ny = s.p.y[1] - s.p.y[0], nz = s.p.z[1] - s.p.z[0];
  const double r = std::sqrt(nx * nx + ny * ny + nz * nz);
  nx /= r; ny /= r; nz /= r;
  const double R = 0.5 * s.contact.d;
  // u = v + w x (R n), the grain's surface velocity at the contact
  const double ux = s.p.vx[0] + R * (s.p.wy[0] * nz - s.p.wz[0] * ny);
  const double uz = s.p.vz[0] + R * (s.p.wx[0] * ny - s.p.wy[0] * nx);
  return ux * (-nz) + uz * nx;
}

// A grain without spin dropped onto a fixed sphere with a tangential speed of
// v_n / 2, the normal law undamped (e = 1): the sticking regime. With
// k_t = 2/7 k_n the contact point's tangential oscillation (inertia
// m_t = 2m/7) is exactly as fast as the normal one, so on a flat wall the
// spring and the normal force keep the ratio (2/7) u0 / v_n = 1/7 < mu: the
// contact sticks throughout and separates with its slip reversed, beta = 1.
CaseResult oblique_impact_sticking(Code& code, const std::string& dir) {
  CaseResult r{"oblique_impact_sticking", {}, {}, {}};
  Params P;
  P.contact.mu = 0.5;
  P.contact.gamma_t = 0.0;
  const double speeds[2] = {0.01, 0.1}, phases[2] = {0.47, 0.11};
  for (int k = 0; k < 2; ++k) {
    const double v_n = speeds[k], dt = P.integrate.dt;
    const System s0 = grain_on_fixed_sphere(P, v_n, phases[k], 1.0, {0.0, 0.0, 0.5 * v_n});
    const double m = s0.m, d = s0.contact.d, omega = std::sqrt(P.contact.k_n / m), t_c = M_PI / omega;
    const long long steps = 1 + (long long)std::ceil(3.0 * t_c / dt);
    // The law's continuous-time answer: the reference engine at dt / 64
    // (beta moves by < 2e-6 between dt/64 and dt/128 on these impacts).
    Params fine = P;
    fine.integrate.dt = dt / 64.0;
    const double u0 = contact_point_slip(s0);
    const System converged = reference_trajectory(s0, fine, 64 * steps);
    const System expected = reference_trajectory(s0, P, steps);
    const System got = code.advance(s0, P, steps, (std::filesystem::path(dir) / fmt::format("v{}", v_n)).string());
    double gap = 0.0;
    pair_normal_speed(got, d, gap);
    if (!(gap > 0.0)) throw std::runtime_error(fmt::format("the spheres are still in contact at the end (gap {:.3g})", gap));
    const double beta_limit = -contact_point_slip(converged) / u0, beta_got = -contact_point_slip(got) / u0;
    const double wdt = omega * dt;
    r.checks.push_back({fmt::format("beta = -u_t(after) / u_t(before) at v_n = {}", v_n), beta_limit, beta_got, wdt * wdt,
                        "the contact point's slip along the current tangent, reversed by a contact that sticks: 1 on a flat "
                        "wall (k_t = 2/7 k_n: tangential and normal oscillations in step), plus the fixed sphere's "
                        "curvature (~1.2 v_n t_c / d); expected from granref's reference engine at dt/64; tolerance "
                        "(omega dt)^2: velocity Verlet is second order for the undamped law, the history starting inside "
                        "a step shifts the tangential oscillation against the normal one by < dt ((omega dt)^2 / 2 at "
                        "separation) and the Coulomb limit releases the spring's remainder as f_n vanishes (< (omega dt)^2 / 2)"});
    double worst = 0.0, scale = 0.0;
    const double gv[3] = {got.p.vx[0], got.p.vz[0], got.p.wy[0] * 0.5 * d};
    const double xv[3] = {expected.p.vx[0], expected.p.vz[0], expected.p.wy[0] * 0.5 * d};
    for (int c = 0; c < 3; ++c) { worst = std::max(worst, std::abs(gv[c] - xv[c])); scale = std::max(scale, std::abs(xv[c])); }
    r.checks.push_back({fmt::format("v_n, v_t, R w after vs velocity Verlet at v_n = {}", v_n), 0.0, worst / scale, 1e-9,
                        "granref's reference engine from the same state at the same dt: round-off only"});
  }
  return r;
}

// Every grain's state after K steps of s0 on the code against granref's
// reference engine, each quantity relative to its largest magnitude.
CaseResult against_reference(const std::string& name, const System& s0, const Params& P, long long K, Code& code,
                             const std::string& dir) {
  CaseResult r{name, {}, {}, {}};
  const System expected = reference_trajectory(s0, P, K);
  const System got = code.advance(s0, P, K, dir);
  if (got.p.size() != expected.p.size())
    throw std::runtime_error(fmt::format("{} particles back, {} sent", got.p.size(), expected.p.size()));
  // Round-off: 1e-12 relative to the largest force (the engines' agreement bound,
  // tests/support/tolerances.hpp), grown by at most (1 + omega dt)^2 per step,
  // omega = sqrt(k_n / (m/2)); a factor 10 for single components.
  const double omega = std::sqrt(P.contact.k_n / (0.5 * P.scene.m));
  const double tol = 10.0 * 1e-12 * std::pow(1.0 + omega * P.integrate.dt, 2.0 * double(K));
  const std::string basis = fmt::format(
      "granref's reference engine, {} steps from the same state (0: the state's own forces); 1e-12 (round-off of 12 terms summed in another "
      "order) x (1 + omega dt)^(2K) (a step's largest growth, omega = sqrt(2 k_n/m)) x 10 (components)", K);
  struct Quantity {
    const char* name;
    std::vector<const std::vector<double>*> a, b;
    bool grains_only;
  };
  auto three = [](const System& s, auto m0, auto m1, auto m2) {
    return std::vector<const std::vector<double>*>{&(s.p.*m0), &(s.p.*m1), &(s.p.*m2)};
  };
  const std::vector<Quantity> quantities = {
      {"velocity", three(expected, &Particles::vx, &Particles::vy, &Particles::vz),
       three(got, &Particles::vx, &Particles::vy, &Particles::vz), true},
      {"angular velocity", three(expected, &Particles::wx, &Particles::wy, &Particles::wz),
       three(got, &Particles::wx, &Particles::wy, &Particles::wz), true},
      {"force", three(expected, &Particles::fx, &Particles::fy, &Particles::fz),
       three(got, &Particles::fx, &Particles::fy, &Particles::fz), true},
      {"torque", three(expected, &Particles::tx, &Particles::ty, &Particles::tz),
       three(got, &Particles::tx, &Particles::ty, &Particles::tz), true},
  };
  for (const auto& q : quantities) {
    const std::size_t n = q.grains_only ? expected.n_grains : expected.p.size();
    double scale = 0.0, worst = 0.0;
    for (int c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < n; ++i) {
        scale = std::max(scale, std::abs((*q.a[c])[i]));
        worst = std::max(worst, std::abs((*q.a[c])[i] - (*q.b[c])[i]));
      }
    if (!(scale > 0.0)) {  // e.g. the spins of a frictionless state: the code's must be zero too
      r.checks.push_back({fmt::format("{}, max |value| (zero expected)", q.name), 0.0, worst, tol,
                          "the expected " + std::string(q.name) + " is zero everywhere: absolute, " + basis});
      continue;
    }
    r.checks.push_back({fmt::format("{}, max deviation / max |value|", q.name), 0.0, worst / scale, tol, basis});
  }
  // The top plate: granref keeps its velocity as the body's, not per member.
  const double v_scale = std::max({std::abs(expected.top.VX), std::abs(expected.top.VZ), 1e-300});
  r.checks.push_back({"top plate velocity, max deviation / max |value|", 0.0,
                      std::max(std::abs(got.top.VX - expected.top.VX), std::abs(got.top.VZ - expected.top.VZ)) / v_scale,
                      tol, basis});
  // Positions: modulo the periodic box (another code may wrap them).
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.p.size(); ++i) {
    double dx = got.p.x[i] - expected.p.x[i], dy = got.p.y[i] - expected.p.y[i], dz = got.p.z[i] - expected.p.z[i];
    expected.box.minimum_image(dx, dy, dz);
    worst = std::max({worst, std::abs(dx), std::abs(dy), std::abs(dz)});
  }
  r.checks.push_back({"position, max deviation / d", 0.0, worst / P.scene.d, tol, basis});
  return r;
}

// A moving, colliding, sliding packing: the stick-slip case's 60-grain cell
// (one gamma_n) with tangential damping, prepared, agitated, every contact new.
CaseResult packing(const std::string& name, long long K, Code& code, const std::string& dir,
                   const std::string& normal = "hooke") {
  Params P = stick_slip_case_params();
  P.contact.gamma_t = 1.0;
  P.contact.normal = normal;
  const System s0 = packing(prepared_stick_slip(P, "reference"), {0.3, 0.6 / P.scene.d, P.scene.seed});
  return against_reference(name, s0, P, K, code, dir);
}

struct Entry {
  CaseInfo info;
  std::function<CaseResult(Code&, const std::string&)> run;
};

const std::vector<Entry>& registry() {
  static const std::vector<Entry> all = {
      {{"normal_impact_grain_grain",
        "two grains head-on at v_n = 0.01, 0.1, 1, contact starting at phases 0.11, 0.47, 0.83 of a step (k_n = 1000, e = 0.88, dt = 5e-3): restitution against e and "
        "against velocity Verlet at that dt"},
       [](Code& c, const std::string& d) { return normal_impact("normal_impact_grain_grain", false, c, d); }},
      {{"normal_impact_grain_wall",
        "a grain head-on on a fixed sphere (m_eff = m), same speeds: restitution against e and against velocity "
        "Verlet at that dt"},
       [](Code& c, const std::string& d) { return normal_impact("normal_impact_grain_wall", true, c, d); }},
      {{"normal_impact_clamped",
        "a grain head-on on a grain and on a fixed sphere, the force clamped (contact.clamp = true: never "
        "attractive), same speeds and phases, e = 0.5, dt = 5e-4: restitution against the clamped law's (0.550: the "
        "contact ends before the overlap closes) and against velocity Verlet at that dt"},
       [](Code& c, const std::string& d) {
         CaseResult r = normal_impact("normal_impact_clamped", false, c, (std::filesystem::path(d) / "grain").string(), true);
         CaseResult w = normal_impact("normal_impact_clamped", true, c, (std::filesystem::path(d) / "wall").string(), true);
         for (auto* part : {&r, &w})
           for (auto& k : part->checks) k.quantity = (part == &r ? "grain-grain " : "grain-wall ") + k.quantity;
         r.checks.insert(r.checks.end(), w.checks.begin(), w.checks.end());
         return r;
       }},
      {{"oblique_impact_sliding",
        "a grain spinning so that its contact point slips at 5 v_n, head-on on a fixed sphere at v_n = 0.01, 0.1 "
        "(mu = 0.5, k_t = 2/7 k_n, one gamma_n): gross sliding, the impulses against the Coulomb limit and the spin against the "
        "torque, and against velocity Verlet at that dt"},
       [](Code& c, const std::string& d) { return oblique_impact_sliding(c, d); }},
      {{"oblique_impact_sliding_clamped",
        "oblique_impact_sliding with the normal force clamped (contact.clamp = true: never attractive): the "
        "tangential impulse is then mu times the normal one exactly; the spin against the torque, and against "
        "velocity Verlet at that dt"},
       [](Code& c, const std::string& d) { return oblique_impact_sliding(c, d, true); }},
      {{"oblique_impact_sticking",
        "a grain without spin, tangential speed v_n / 2, head-on on a fixed sphere at v_n = 0.01, 0.1 (mu = 0.5, "
        "k_t = 2/7 k_n, undamped normal law, e = 1): the contact sticks, its slip is reversed (beta = 1 on a flat "
        "wall); beta against the law's continuous-time answer, and against velocity Verlet at that dt"},
       [](Code& c, const std::string& d) { return oblique_impact_sticking(c, d); }},
      {{"packing_forces",
        "a prepared 60-grain stick-slip cell, agitated (speeds 0.3, spins 0.6 rms), with friction (mu = 0.5, "
        "gamma_t = 1, one gamma_n): every particle's force and torque at that state against granref's reference "
        "engine"},
       [](Code& c, const std::string& d) { return packing("packing_forces", 0, c, d); }},
      {{"packing_trajectory",
        "the same packing after 40 steps: every particle's position, velocity, spin, force and torque against "
        "granref's reference engine"},
       [](Code& c, const std::string& d) { return packing("packing_trajectory", 40, c, d); }},
      {{"hertz_normal_impact",
        "two grains head-on with Silbert's model H (contact.normal = hertz: spring and dashpot times "
        "sqrt(delta/d)) at v_n = 0.01, 0.1, 1: restitution against the continuous law's, which rises as impacts "
        "slow, and against velocity Verlet at that dt"},
       [](Code& c, const std::string& d) { return hertz_normal_impact(c, d); }},
      {{"hertz_packing_forces",
        "the packing cases' state with model H (k_t and gamma_t times sqrt(delta/d) too): every particle's force "
        "and torque against granref's reference engine"},
       [](Code& c, const std::string& d) { return packing("hertz_packing_forces", 0, c, d, "hertz"); }},
      {{"hertz_packing_trajectory",
        "the same after 40 steps: every particle's position, velocity, spin, force and torque against granref's "
        "reference engine"},
       [](Code& c, const std::string& d) { return packing("hertz_packing_trajectory", 40, c, d, "hertz"); }},
      {{"homogeneous_cooling",
        "1000 grains, a gas at phi = 0.02 in a box periodic in x, y and z (29.7 d), T0 = 0.16, e = 0.88, "
        "frictionless, cooling freely for two Haff times: T(t) against Haff's law with Enskog's t0, and the gas's "
        "homogeneity (coarse-grained flow energy, density variance)"},
       [](Code& c, const std::string& d) { return homogeneous_cooling(c, d); }},
      {{"stick_slip_short",
        "the packing cases' 60-grain cell (mu = 0.5, one gamma_n) driven at V_d = 0.01 for t = 6000 from the end "
        "of its first slip of S >= 1 d, every contact new: the macroscopic friction at slip onset and the slip "
        "rate of the slips of S >= 1 d against granref's reference engine over t = 30000, with error bars"},
       [](Code& c, const std::string& d) { return stick_slip_short(c, d); }},
      // Chung & Ooi (2011), Hertz-Mindlin from material constants, SI (case_chung_ooi.cpp)
      {{"chung_ooi_1",
        "Chung-Ooi test 1: two identical spheres head-on at 10 m/s each (R = 10 mm; glass, limestone), elastic: "
        "delta_max, F_max, t_c and e against Hertz's closed forms"},
       [](Code& c, const std::string& d) { return chung_ooi(1, c, d); }},
      {{"chung_ooi_2",
        "Chung-Ooi test 2: a sphere (R = 0.1 m; aluminium alloy, magnesium alloy) on a rigid plane at 0.2 m/s, "
        "elastic: delta_max, F_max, t_c and e against Hertz's closed forms"},
       [](Code& c, const std::string& d) { return chung_ooi(2, c, d); }},
      {{"chung_ooi_3",
        "Chung-Ooi test 3: a sphere (R = 2.5 mm; aluminium oxide, cast iron) on a plane at 3.9 m/s with Tsuji's "
        "dashpot of e = 0.2 to 1: the restitution against the damped Hertzian collision's"},
       [](Code& c, const std::string& d) { return chung_ooi(3, c, d); }},
      {{"chung_ooi_4",
        "Chung-Ooi test 4: oblique impacts on a plane at 3.9 m/s, incident angle 5 to 80 degrees (R = 2.5 mm; "
        "aluminium oxide, aluminium alloy; mu = 0.092, e = 0.98): v_t and R w after, against the law in "
        "continuous time and rigid-body sliding"},
       [](Code& c, const std::string& d) { return chung_ooi(4, c, d); }},
      {{"chung_ooi_5",
        "Chung-Ooi test 5: oblique impacts on a plane at v_n = 5 m/s, v_t = 0.5 to 20 m/s (R = 10 mm; steel, "
        "polyethylene; mu = 0.3, elastic): v_t and R w after, against the law in continuous time and rigid-body "
        "sliding"},
       [](Code& c, const std::string& d) { return chung_ooi(5, c, d); }},
      {{"chung_ooi_6",
        "Chung-Ooi test 6: a spinning sphere (w = 0.175 to 21 rad/s, R = 0.1 m; aluminium alloy, nylon; mu = 0.4, "
        "e = 0.5) on a plane at v_n = 0.2 m/s: v_t and R w after, against the law in continuous time and "
        "rigid-body sliding"},
       [](Code& c, const std::string& d) { return chung_ooi(6, c, d); }},
      {{"chung_ooi_7",
        "Chung-Ooi test 7: two identical spheres (R = 0.1 m; aluminium alloy, copper; mu = 0.4, e = 0.5) head-on "
        "at 0.2 m/s each with the same spin, 0.175 to 22 rad/s: v_t and R w after, against the law in continuous "
        "time"},
       [](Code& c, const std::string& d) { return chung_ooi(7, c, d); }},
      {{"chung_ooi_8",
        "Chung-Ooi test 8: a spinning sphere (R = 0.1 m, 0.175 to 22 rad/s) onto a larger one at rest (R = 0.5 m, "
        "1000 times denser; aluminium alloy, nylon; mu = 0.4, e = 0.5) at 0.2 m/s: v_t and R w after, against "
        "the law in continuous time"},
       [](Code& c, const std::string& d) { return chung_ooi(8, c, d); }},
  };
  return all;
}

// A case run in its own folder work_dir/name, what the code throws made its
// result: a law the code's deck cannot express makes it not run, any other
// exception a failure naming the code and why.
CaseResult run_guarded(const std::string& name, Code& code, const std::string& work_dir,
                       const std::function<CaseResult(const std::string& dir)>& run) {
  const std::string dir = (std::filesystem::path(work_dir) / name).string();
  try {
    std::filesystem::create_directories(dir);
    return run(dir);
  } catch (const LawNotExported& ex) {
    CaseResult r{name, {}, {}, {}};
    r.not_run = ex.what();
    return r;
  } catch (const std::exception& ex) {
    return CaseResult{name, {}, fmt::format("{}: {}", code.name(), ex.what()), {}};
  }
}

}  // namespace

const std::vector<CaseInfo>& cases() {
  static const std::vector<CaseInfo> infos = [] {
    std::vector<CaseInfo> v;
    for (const auto& e : registry()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

const std::vector<CaseInfo>& state_cases() {
  static const std::vector<CaseInfo> infos = {
      {"state_forces", "your state (--state CKPT): every particle's force and torque at it against granref's "
                       "reference engine, with its own parameters, every contact new (no code's input carries "
                       "histories)"},
      {"state_trajectory", "your state after 40 steps: every position, velocity, spin, force and torque against "
                           "granref's reference engine"},
  };
  return infos;
}

CaseResult run_state_case(const std::string& name, const System& s0, const Params& P, Code& code,
                          const std::string& work_dir) {
  const long long K = name == "state_forces" ? 0 : name == "state_trajectory" ? 40 : -1;
  if (K < 0) throw std::invalid_argument(fmt::format("unknown state case '{}' (state_forces, state_trajectory)", name));
  return run_guarded(name, code, work_dir, [&](const std::string& dir) {
    // Every contact new: another code's input (a LAMMPS data file) carries no
    // contact histories, so the common ground is the state without them.
    System fresh = s0;
    fresh.history.clear();
    return against_reference(name, fresh, P, K, code, dir);
  });
}

CaseResult run_case(const std::string& name, Code& code, const std::string& work_dir) {
  for (const auto& e : registry())
    if (e.info.name == name) return run_guarded(name, code, work_dir, [&](const std::string& dir) { return e.run(code, dir); });
  std::string names;
  for (const auto& e : registry()) names += (names.empty() ? "" : ", ") + e.info.name;
  throw std::invalid_argument(fmt::format("unknown case '{}' (cases: {})", name, names));
}

}  // namespace granref::validation
