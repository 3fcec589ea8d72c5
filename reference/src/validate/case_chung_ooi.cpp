// The eight particle-impact benchmarks of Chung & Ooi (2011), "Benchmark
// tests for verifying discrete element modelling codes at particle impact
// level", Granular Matter 13, 643-656, as validate cases (docs/validation-of-
// other-codes.md "The Chung-Ooi tests"). The law is Hertz-Mindlin from
// material constants (contact.normal = hertz_material, damping tsuji,
// tangential mindlin); the numbers are SI (m, kg, s, Pa), as the benchmark
// gives them: granref's engines take any consistent units, and a case's
// numbers are its units.
//
// Each impact is scored against its reference:
//   - the normal impacts (tests 1-3) against the scaled Hertzian collision
//     (contact/hertz_material.hpp tsuji_collision: Hertz's closed forms for
//     the undamped contact, corrected for Tsuji's dashpot);
//   - the oblique and spinning impacts (tests 4-8), which have no closed form
//     while the contact sticks, against granref's reference engine at dt/16
//     (the law in continuous time), and, where the contact slides throughout,
//     against rigid-body sliding's closed form as well.
// Tolerances: velocity Verlet is second order, so a step's error in any
// quantity of the collision is bounded by (omega dt)^2 relative to its scale,
// omega the fastest of the contact's normal and tangential frequencies at its
// deepest overlap (a bound with a margin of 8 over the harmonic oscillator's
// (omega dt)^2 / 8 amplitude error); each check states its own.
//
// Every case writes its points (the figure's data) to <dir>/points.tsv.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "granref/contact/hertz_material.hpp"
#include "granref/engine/walls.hpp"
#include "granref/io/output.hpp"
#include "granref/scene/stick_slip.hpp"
#include "granref/validate/validate.hpp"
#include "case_chung_ooi.hpp"

namespace granref::validation {

namespace {

namespace fs = std::filesystem;

struct Material {
  const char* name;
  double E, nu, rho;
};

// The benchmark's materials (Chung & Ooi 2011, Tables 1-8, as Yade's and
// PySPH's published runs of the tests take them).
constexpr Material glass{"glass", 4.8e10, 0.20, 2800};
constexpr Material limestone{"limestone", 2.0e10, 0.25, 2500};
constexpr Material al_alloy_2{"aluminium alloy", 7.0e10, 0.30, 2699};
constexpr Material mg_alloy{"magnesium alloy", 4.0e10, 0.35, 1800};
constexpr Material al_oxide{"aluminium oxide", 3.8e11, 0.23, 4000};
constexpr Material cast_iron{"cast iron", 1.0e11, 0.25, 7000};
constexpr Material al_alloy{"aluminium alloy", 7.0e10, 0.33, 2700};
constexpr Material steel{"steel", 2.08e11, 0.30, 7850};
constexpr Material polyethylene{"polyethylene", 1.0e9, 0.40, 1400};
constexpr Material nylon{"nylon", 2.5e9, 0.40, 1000};
constexpr Material copper{"copper", 1.2e11, 0.35, 8900};

// The rigid plane: the sphere's material 1000 times stiffer (as Yade's runs
// of the benchmark; E* is then within 0.1% of the rigid plane's, and every
// reference below takes the pair's own E*).
constexpr double kPlaneStiffening = 1000.0;
// Steps of the code per contact, and the reference's refinement.
constexpr double kStepsPerContact = 500.0;
constexpr long long kRefine = 16;

// One impact along z: sphere 0 above moving down onto sphere 1 below (moving
// up), or onto a floor at z = 0. Tangential motion along x, spins about y.
struct Impact {
  Material mat;
  double R0 = 0.0, rho0 = 0.0;  // rho0 = 0: the material's
  bool floor = true;
  double R1 = 0.0, rho1 = 0.0;  // sphere 1 (floor = false)
  double v0 = 0.0, v1 = 0.0;    // normal speeds toward each other (> 0: approaching)
  double vt0 = 0.0;             // sphere 0's velocity along x
  double w0 = 0.0, w1 = 0.0;    // spins about y
  double e = 1.0, mu = 0.0;
};

double mass_of_sphere(double R, double rho) { return rho * 4.0 / 3.0 * M_PI * R * R * R; }
// The two spheres' masses (rho = 0: the material's density).
double mass0(const Impact& im) { return mass_of_sphere(im.R0, im.rho0 > 0 ? im.rho0 : im.mat.rho); }
double mass1(const Impact& im) { return mass_of_sphere(im.R1, im.rho1 > 0 ? im.rho1 : im.mat.rho); }

// The case's law and numbers at the step dt.
Params law_of(const Impact& im, double dt) {
  Params P;
  P.integrate.dt = dt;
  P.contact.normal = "hertz_material";
  P.contact.damping = "tsuji";
  P.contact.e = im.e;
  P.contact.mu = im.mu;
  P.contact.tangential = "mindlin";
  P.contact.gamma_t_ratio = 0.0;
  // no attractive force: Thornton's contact, and the law the codes share (Yade's Mindlin law sets
  // the normal force to 0 where the dashpot would pull, pair granular's limit_damping does)
  P.contact.clamp = true;
  P.materials = {{im.mat.E, im.mat.nu}, {kPlaneStiffening * im.mat.E, im.mat.nu}};
  P.scene.d = 2.0 * im.R0;
  P.scene.m = mass0(im);
  P.integrate.skin = 0.1 * im.R0;
  P.integrate.max_overlap = 0.1 * im.R0;
  return P;
}

// The pair's constants and the Hertzian scales of its collision.
struct Scales {
  double m_eff, R_star, k_H, G8, v;  // k_H = (4/3) E* sqrt(R*), G8 = 8 G*, v the approach speed
  contact::TsujiCollision c;         // the scaled collision
  double delta0, t0;                 // delta_0 = (m_eff v^2 / k_H)^(2/5), t_0 = delta_0 / v
  double m_t;                        // the contact point's tangential inertia: 1/m_t = (7/2) (1/m_0 + 1/m_1)
  double omega;                      // the fastest frequency at the deepest overlap
  double alpha;                      // Tsuji's alpha(e)
  double delta_max() const { return c.x_max * delta0; }
  double F_max() const { return k_H * std::pow(delta_max(), 1.5); }  // the dashpot is 0 at the deepest point
  // Tsuji's dashpot starts as delta^(1/4), not smoothly, so the step in which
  // the contact begins carries an error up to the dashpot's impulse over that
  // step, alpha sqrt(m* k_H) (v dt)^(1/4) v dt: relative to m* v,
  double onset(double dt) const { return alpha * std::sqrt(k_H / m_eff) * std::pow(v * dt, 0.25) * dt; }
  // the tolerance: second order at omega, plus the onset
  double tolerance(double dt) const { return std::pow(omega * dt, 2) + onset(dt); }
  double t_c() const { return c.s_c * t0; }
};

Scales scales_of(const Impact& im) {
  Scales s{};
  const double m0 = mass0(im);
  const double inv1 = im.floor ? 0.0 : 1.0 / mass1(im);
  s.m_eff = 1.0 / (1.0 / m0 + inv1);
  s.R_star = im.floor ? im.R0 : im.R0 * im.R1 / (im.R0 + im.R1);
  const Material other = im.floor ? Material{"plane", kPlaneStiffening * im.mat.E, im.mat.nu, 0} : im.mat;
  s.k_H = 4.0 / 3.0 * contact::effective_modulus(im.mat.E, im.mat.nu, other.E, other.nu) * std::sqrt(s.R_star);
  s.G8 = 8.0 * contact::effective_shear_modulus(im.mat.E, im.mat.nu, other.E, other.nu);
  s.v = im.v0 + im.v1;
  s.alpha = contact::tsuji_alpha(im.e);
  s.c = contact::tsuji_collision(s.alpha, true);
  s.delta0 = std::pow(s.m_eff * s.v * s.v / s.k_H, 0.4);
  s.t0 = s.delta0 / s.v;
  s.m_t = 1.0 / (3.5 * (1.0 / m0 + inv1));
  const double a_max = std::sqrt(s.delta_max() * s.R_star);
  const double k_n = 1.5 * s.k_H * std::sqrt(s.delta_max());  // d f / d delta at the deepest overlap
  const double omega_n = std::sqrt(k_n / s.m_eff);
  const double omega_t = im.mu > 0.0 ? std::sqrt(s.G8 * a_max / s.m_t) : 0.0;
  s.omega = std::max(omega_n, omega_t);
  return s;
}

// The state: the contact begins at the given phase of the first step.
System impact_state(const Impact& im, const Params& P, double dt, double phase) {
  const Scales sc = scales_of(im);
  const double gap = phase * sc.v * dt;
  const double D = 2.0 * std::max(im.R0, im.R1);
  System s;
  s.scene = SceneKind::collision;
  s.box = Box{20.0 * D, 20.0 * D};
  s.m = P.scene.m;
  s.contact = contact_model_for(P);
  const double c = 10.0 * D;
  std::vector<double> radius, mass;
  const double m0 = mass0(im);
  if (im.floor) {
    s.p.add(c, c, im.R0 + gap, Body::grain);
    radius = {im.R0};
    mass = {m0};
  } else {
    s.p.add(c, c, 2.0 * D + im.R1 + im.R0 + gap, Body::grain);
    s.p.add(c, c, 2.0 * D, Body::grain);
    radius = {im.R0, im.R1};
    mass = {m0, mass1(im)};
    s.p.vz[1] = im.v1;
    s.p.wy[1] = im.w1;
  }
  s.p.vx[0] = im.vt0;
  s.p.vz[0] = -im.v0;
  s.p.wy[0] = im.w0;
  s.n_grains = s.p.size();
  s.bottom_begin = s.bottom_end = s.p.size();
  s.p.material.assign(s.p.size(), 0);
  give_own_sizes(s, radius, mass);
  if (im.floor) give_walls(s, {Wall{0.0, +1, 1}});
  s.contact.check();
  return s;
}

// The normal gap (centre distance less the radii, or height less the radius)
// and its rate.
struct Gap {
  double gap, rate;
};
Gap gap_of(const System& s) {
  if (s.walls.size() == 1) return {s.p.z[0] - s.p.radius[0], s.p.vz[0]};
  const double dx = s.p.x[0] - s.p.x[1], dy = s.p.y[0] - s.p.y[1], dz = s.p.z[0] - s.p.z[1];
  const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double rate = (dx * (s.p.vx[0] - s.p.vx[1]) + dy * (s.p.vy[0] - s.p.vy[1]) + dz * (s.p.vz[0] - s.p.vz[1])) / r;
  return {r - s.p.radius[0] - s.p.radius[1], rate};
}

struct Run {
  System s0, got, reference;
  long long steps;
  double dt;
  int changes = 0;  // the reference's changes between sticking and sliding while in contact
};

// The impact on the code at dt = t_c / 500 to well after separation, and on
// granref's reference engine at dt / 16 (when fine).
Run run_impact(const Impact& im, double phase, Code& code, const std::string& dir, bool fine) {
  const Scales sc = scales_of(im);
  Run r;
  r.dt = sc.t_c() / kStepsPerContact;
  const Params P = law_of(im, r.dt);
  r.s0 = impact_state(im, P, r.dt, phase);
  r.steps = 1 + (long long)std::ceil(1.5 * sc.t_c() / r.dt);
  r.got = code.advance(r.s0, P, r.steps, dir);
  if (!(gap_of(r.got).gap > 0.0))
    throw std::runtime_error(fmt::format("{}: the spheres are still in contact at the end (gap {:.3g} m)", dir,
                                         gap_of(r.got).gap));
  if (fine) {
    Params Pf = P;
    Pf.integrate.dt = r.dt / double(kRefine);
    int sliding = -1;  // not yet in contact
    r.reference = advance_on_engine("reference", r.s0, Pf, kRefine * r.steps, 1, [&](const System& s) {
      if (s.last.n_contacts == 0) return;
      const int now = s.last.n_sliding > 0 ? 1 : 0;
      if (sliding >= 0 && now != sliding) ++r.changes;
      sliding = now;
    });
  }
  return r;
}

// One row of points.tsv: the figure's data.
struct Point {
  std::string material, x_name;
  double x;
  std::string quantity;
  double reference, closed_form, measured;  // closed_form: rigid-body sliding (NaN: its slip would stop, or no plane)
};

void write_points(const std::string& dir, const std::vector<Point>& points) {
  std::string out = "# material\tx_name\tx\tquantity\treference\tclosed_form\tmeasured\n";
  for (const Point& p : points)
    out += fmt::format("{}\t{}\t{:.17g}\t{}\t{:.17g}\t{:.17g}\t{:.17g}\n", p.material, p.x_name, p.x, p.quantity, p.reference,
                       p.closed_form, p.measured);
  fs::create_directories(dir);
  write_file_atomic((fs::path(dir) / "points.tsv").string(), out);
}

std::string tolerance_basis(const Scales& sc, double dt) {
  return fmt::format("tolerance (omega dt)^2 + alpha sqrt(k_H / m*) (v dt)^(1/4) dt = {:.3g} + {:.3g}: velocity "
                     "Verlet is second order, omega = {:.4g}/s the contact's fastest frequency at its deepest overlap, "
                     "dt = t_c / {}; plus the step where Tsuji's dashpot (~ delta^(1/4)) sets in, at most its impulse "
                     "over that step (relative to m* v)",
                     std::pow(sc.omega * dt, 2), sc.onset(dt), sc.omega, kStepsPerContact);
}

// Tests 1-3: head-on impacts. The restitution, the contact's duration (from
// the free flight after it: t_c = t_end - gap_end / rate_end - gap_0 / v), and
// with deep = true the overlap and the force at the deepest point (a second
// run stopped at the step nearest it).
void normal_checks(CaseResult& r, std::vector<Point>& points, const Impact& im, double phase, Code& code,
                   const std::string& dir, bool deep, const std::string& x_name, double x) {
  const Scales sc = scales_of(im);
  const Run run = run_impact(im, phase, code, dir, false);
  const double tol = sc.tolerance(run.dt);
  const std::string basis = tolerance_basis(sc, run.dt);
  const std::string tag = fmt::format("{}, {} = {}", im.mat.name, x_name, x);
  const Gap end = gap_of(run.got);
  const double e_got = end.rate / sc.v;
  const double t_start = phase * run.dt;
  const double t_c_got = double(run.steps) * run.dt - end.gap / end.rate - t_start;
  r.checks.push_back({fmt::format("e, {}", tag), sc.c.e, e_got, tol,
                      fmt::format("the Hertzian collision with Tsuji's dashpot of e = {} (alpha = {:.6g}), scaled: "
                                  "its restitution; {}", im.e, sc.alpha, basis)});
  points.push_back({im.mat.name, x_name, x, "e", sc.c.e, im.e, e_got});
  if (!deep) return;
  r.checks.push_back({fmt::format("t_c / expected, {}", tag), 1.0, t_c_got / sc.t_c(), tol,
                      fmt::format("t_c = {:.6g} s: Hertz's 2.868 (m*^2 / (R* E*^2 v))^(1/5) = {:.6g} s times the "
                                  "scaled collision's s_c / 3.2180 for the dashpot; measured from the free flight "
                                  "after the contact; {}", sc.t_c(), 2.8682 * std::pow(sc.m_eff * sc.m_eff / (sc.R_star *
                                  std::pow(0.75 * sc.k_H / std::sqrt(sc.R_star), 2) * sc.v), 0.2), basis)});
  points.push_back({im.mat.name, x_name, x, "t_c", sc.t_c(), sc.t_c(), t_c_got});
  // the deepest point: the step nearest s_max t_0 after the contact began
  const long long k = std::llround((t_start + sc.c.s_max * sc.t0) / run.dt);
  const System mid = code.advance(run.s0, law_of(im, run.dt), k, (fs::path(dir) / "deepest").string());
  const double delta = -gap_of(mid).gap;
  const double F = std::sqrt(mid.p.fx[0] * mid.p.fx[0] + mid.p.fy[0] * mid.p.fy[0] + mid.p.fz[0] * mid.p.fz[0]);
  const double F_max = sc.F_max();
  const double off = std::abs(double(k) * run.dt - t_start - sc.c.s_max * sc.t0);  // <= dt / 2
  const double alpha = sc.alpha;
  r.checks.push_back({fmt::format("delta_max / expected, {}", tag), 1.0, delta / sc.delta_max(), tol,
                      fmt::format("delta_max = {:.6g} m: Hertz's (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) times the "
                                  "scaled collision's x_max / (5/4)^(2/5) = {:.8f} for the dashpot, read {:.3g} dt "
                                  "from its time; {} (the reading off its time adds (omega dt)^2 / 8 at most)",
                                  sc.delta_max(), sc.c.x_max / std::pow(1.25, 0.4), off / run.dt, basis)});
  r.checks.push_back({fmt::format("F at delta_max / expected, {}", tag), 1.0, F / F_max,
                      2.0 * tol + alpha * sc.omega * off,
                      fmt::format("F_max = k_H delta_max^(3/2) = {:.6g} N (the dashpot is 0 at the deepest point); "
                                  "tolerance 2 (omega dt)^2 (the force is delta^(3/2)) plus the dashpot's alpha omega "
                                  "|t - t_max| = {:.2g} off its time", F_max, alpha * sc.omega * off)});
  points.push_back({im.mat.name, x_name, x, "delta_max", sc.delta_max(), sc.delta_max(), delta});
  points.push_back({im.mat.name, x_name, x, "F_max", F_max, F_max, F});
}

// The surface slip of sphere 0 against its partner at the contact (along x):
// u = (v_0 - R_0 w_0) - (v_1 + R_1 w_1), the partner a floor at rest or sphere 1.
double slip_of(const System& s) {
  const double u0 = s.p.vx[0] - s.p.radius[0] * s.p.wy[0];
  return s.walls.size() == 1 ? u0 : u0 - (s.p.vx[1] + s.p.radius[1] * s.p.wy[1]);
}

// Rigid-body sliding throughout (the slip never stops): the normal impulse
// J_n = m_eff (1 + e) v, the tangential mu J_n against the slip; sphere 0's
// velocity and spin after it. nan where the slip would stop.
struct Sliding {
  double vt0, w0;
};
Sliding rigid_sliding(const Impact& im, const Scales& sc, double u) {
  const double J_n = sc.m_eff * (1.0 + sc.c.e) * sc.v;
  const double J_t = -(u > 0 ? 1.0 : -1.0) * im.mu * J_n;
  if (std::abs(u) <= im.mu * J_n / sc.m_t) return {std::nan(""), std::nan("")};
  const double m0 = mass0(im);
  const double I0 = 0.4 * m0 * im.R0 * im.R0;
  return {im.vt0 + J_t / m0, im.w0 - im.R0 * J_t / I0};
}

// Tests 4-8: sphere 0's tangential velocity and spin after the impact, against
// the law in continuous time and, sliding throughout, rigid-body sliding.
// v_scale: the speed both quantities are scaled by (the tolerance is relative to it).
void oblique_checks(CaseResult& r, std::vector<Point>& points, const Impact& im, double phase, Code& code,
                    const std::string& dir, const std::string& x_name, double x, double v_scale) {
  const Scales sc = scales_of(im);
  const Run run = run_impact(im, phase, code, dir, true);
  // the onset's normal impulse moves the tangential one by mu times it, and
  // R w by 5/2 of that (relative to v_scale instead of v); and each change
  // between sticking and sliding falls inside a step, where the Coulomb cut
  // is first order: up to mu F_max dt of tangential impulse each, 5/2 of it
  // in R w (velocity Verlet's error halves with dt there, measured: docs)
  const double per_change = 2.5 * im.mu * sc.F_max() * run.dt / (mass0(im) * v_scale);
  const double tol = std::pow(sc.omega * run.dt, 2) + (1.0 + 2.5 * im.mu) * sc.onset(run.dt) * sc.v / v_scale +
                     double(run.changes) * per_change;
  const std::string basis = tolerance_basis(sc, run.dt) + fmt::format(
      ", the onset's share times (1 + 5 mu / 2) v / (the scale); plus {} changes between sticking and sliding in the "
      "reference run, each inside a step: (5/2) mu F_max dt / (m v_scale) = {:.3g} each", run.changes, per_change);
  const std::string tag = fmt::format("{}, {} = {}", im.mat.name, x_name, x);
  // On a plane the normal stays put and the clamped normal force never
  // pulls, so a contact that slides at every step gives J_t = mu J_n exactly
  // (where Tsuji's dashpot, ~ delta^(1/4), outgrows the spring at the first
  // touch, the contact sticks briefly and it does not: the reference run's
  // changes say so). Between two spheres the line of centres turns during
  // the contact and leaks normal impulse into the tangent: there only the
  // law's own answer is the reference.
  const bool slides_throughout = im.floor && run.changes == 0;
  const Sliding slide = im.floor ? rigid_sliding(im, sc, slip_of(run.s0)) : Sliding{std::nan(""), std::nan("")};
  const std::string ref = fmt::format("granref's reference engine at dt / {} (the law in continuous time to "
                                      "(omega dt / {})^2)", kRefine, kRefine);
  const std::string closed = "rigid-body sliding throughout: J_t = mu J_n against the slip, J_n = m* (1 + e) v, "
                             "dv = J_t / m, dw = -R J_t / I";
  struct Q {
    const char* name;
    double got, reference, closed, scale;
  };
  const Q qs[2] = {{"v_t", run.got.p.vx[0], run.reference.p.vx[0], slide.vt0, v_scale},
                   {"R w", im.R0 * run.got.p.wy[0], im.R0 * run.reference.p.wy[0], im.R0 * slide.w0, v_scale}};
  for (const Q& q : qs) {
    r.checks.push_back({fmt::format("{} after / {:.4g} m/s, {}", q.name, q.scale, tag), q.reference / q.scale,
                        q.got / q.scale, tol, ref + "; " + basis});
    if (slides_throughout && std::isfinite(q.closed))
      r.checks.push_back({fmt::format("{} after / {:.4g} m/s vs sliding, {}", q.name, q.scale, tag), q.closed / q.scale,
                          q.got / q.scale, tol, closed + "; " + basis});
    points.push_back({im.mat.name, x_name, x, q.name, q.reference, q.closed, q.got});
  }
  points.push_back({im.mat.name, x_name, x, "v_n", sc.c.e * sc.v, sc.c.e * sc.v, gap_of(run.got).rate});
}

constexpr double kPhases[3] = {0.11, 0.47, 0.83};

std::string sub(const std::string& dir, const Material& m, double x) {
  std::string name = m.name;
  std::replace(name.begin(), name.end(), ' ', '_');
  return (fs::path(dir) / fmt::format("{}-{}", name, x)).string();
}

}  // namespace

CaseResult chung_ooi(int test, Code& code, const std::string& dir) {
  CaseResult r{fmt::format("chung_ooi_{}", test), {}, {}, {}};
  std::vector<Point> points;
  int n = 0;
  auto phase = [&] { return kPhases[n++ % 3]; };
  switch (test) {
    case 1:  // two identical spheres head-on, 10 m/s each, elastic
      for (const Material& m : {glass, limestone}) {
        Impact im{m, 0.010, 0, false, 0.010, 0, 10.0, 10.0, 0, 0, 0, 1.0, 0.0};
        normal_checks(r, points, im, phase(), code, sub(dir, m, 10), true, "v", 10.0);
      }
      break;
    case 2:  // a sphere on a rigid plane at 0.2 m/s, elastic
      for (const Material& m : {al_alloy_2, mg_alloy}) {
        Impact im{m, 0.10, 0, true, 0, 0, 0.2, 0, 0, 0, 0, 1.0, 0.0};
        normal_checks(r, points, im, phase(), code, sub(dir, m, 0.2), true, "v", 0.2);
      }
      break;
    case 3:  // a sphere on a plane at 3.9 m/s, over the restitution
      for (const Material& m : {al_oxide, cast_iron})
        for (double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
          Impact im{m, 0.0025, 0, true, 0, 0, 3.9, 0, 0, 0, 0, e, 0.0};
          normal_checks(r, points, im, phase(), code, sub(dir, m, e), false, "e_input", e);
        }
      break;
    case 4:  // oblique on a plane, |v| = 3.9 m/s, over the incident angle (from the normal)
      for (const Material& m : {al_oxide, al_alloy})
        for (double deg : {5.0, 15.0, 25.0, 35.0, 45.0, 60.0, 80.0}) {
          const double th = deg * M_PI / 180.0;
          Impact im{m, 0.0025, 0, true, 0, 0, 3.9 * std::cos(th), 0, 3.9 * std::sin(th), 0, 0, 0.98, 0.092};
          oblique_checks(r, points, im, phase(), code, sub(dir, m, deg), "angle_deg", deg, 3.9);
        }
      break;
    case 5:  // oblique on a plane, v_n = 5 m/s, over the tangential speed
      for (const Material& m : {steel, polyethylene})
        for (double vt : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
          Impact im{m, 0.010, 0, true, 0, 0, 5.0, 0, vt, 0, 0, 1.0, 0.3};
          oblique_checks(r, points, im, phase(), code, sub(dir, m, vt), "v_t", vt, 5.0);
        }
      break;
    case 6:  // a spinning sphere on a plane, v_n = 0.2 m/s, over the spin
      for (const Material& m : {al_alloy, nylon})
        for (double w : {0.175, 0.5, 1.3, 3.0, 7.0, 21.0}) {
          Impact im{m, 0.10, 0, true, 0, 0, 0.2, 0, 0, w, 0, 0.5, 0.4};
          oblique_checks(r, points, im, phase(), code, sub(dir, m, w), "w", w, 0.2);
        }
      break;
    case 7:  // two identical spheres head-on at 0.2 m/s each, the same spin (their surfaces slip at 2 R w), over the spin
      for (const Material& m : {al_alloy, copper})
        for (double w : {0.175, 0.5, 1.3, 3.0, 7.0, 22.0}) {
          Impact im{m, 0.10, 0, false, 0.10, 0, 0.2, 0.2, 0, w, w, 0.5, 0.4};
          oblique_checks(r, points, im, phase(), code, sub(dir, m, w), "w", w, 0.2);
        }
      break;
    case 8:  // a small spinning sphere onto a large one at rest (R 0.1 and 0.5 m, 1000 times denser), 0.2 m/s
      for (const Material& m : {al_alloy, nylon})
        for (double w : {0.175, 0.5, 1.3, 3.0, 7.0, 22.0}) {
          Impact im{m, 0.10, 0, false, 0.50, 1000.0 * m.rho, 0.2, 0.0, 0, w, 0, 0.5, 0.4};
          oblique_checks(r, points, im, phase(), code, sub(dir, m, w), "w", w, 0.2);
        }
      break;
    default:
      throw std::invalid_argument(fmt::format("chung_ooi: no test {} (1 to 8)", test));
  }
  write_points(dir, points);
  return r;
}

}  // namespace granref::validation
