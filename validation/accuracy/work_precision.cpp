// The work-precision study (docs/accuracy.md): every integrator
// of integrate/integrator.hpp over a sweep of dt (dopri5: of its tolerance),
// on four problems, against cost (force evaluations and wall time per unit of
// simulated time); the stability map; the single-precision experiment.
//   build/release/validation/accuracy/work_precision [--start CKPT] [--out FILE.json] [--quick]
// CKPT: a replica start checkpoint of the paper's scene (default: the
// committed validation/campaign/paper/replicas/s0003-d10-q1.start.ckpt).
// Writes one JSON file; validation/plots/plot_accuracy.py draws the charts.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granref/protocol/state.hpp"
#include "granref/contact/spring_dashpot.hpp"
#include "granref/integrate/integrator.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/observe/ledger.hpp"
#include "granref/scene/binary_collision.hpp"
#include "granref/protocol/collision.hpp"
#include "granref/scene/stick_slip.hpp"

using namespace granref;
using json = nlohmann::json;

namespace {

const double dt_paper = 5e-3;
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One run of an integrator: error, cost, and whether it failed (and why).
struct Point {
  double knob = 0.0;  // dt, or dopri5's tolerance
  double dt = 0.0;
  double error = NAN;
  double evals_per_time = NAN, wall_per_time = NAN;
  std::string failure;
};
json to_json(const Point& p) {
  return {{"knob", p.knob}, {"dt", p.dt}, {"error", std::isfinite(p.error) ? json(p.error) : json(nullptr)},
          {"evals_per_time", p.evals_per_time}, {"wall_per_time", p.wall_per_time}, {"failure", p.failure}};
}

// Runs `body` (which steps the integrator over simulated time T) and fills cost and failure.
template <class Body>
Point measure(double knob, double dt, double T, Integrator& integ, Body body) {
  Point pt;
  pt.knob = knob; pt.dt = dt;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    pt.error = body();
  } catch (const InstabilityError& e) {
    pt.failure = e.what();
  }
  const double wall = seconds_since(t0);
  pt.evals_per_time = double(integ.force_evaluations) / T;
  pt.wall_per_time = wall / T;
  return pt;
}

// ---- problem 1: restitution of a binary collision ---------------------------
struct CollisionResult { double e = NAN; std::string failure; };
// The spheres' restitution along the line of centres, separation judged from
// the positions (the forces of a lazy method may be a stage's).
CollisionResult collide(Method m, BinaryCollisionSpec spec, double dt, double tol, long long* evals = nullptr) {
  System s = binary_collision(spec);
  auto engine = make_engine("reference", EngineConfig{s.box, s.contact});
  auto integ = make_integrator(m, StepConfig{dt, 0.5 * spec.d}, tol);
  CollisionResult out;
  try {
    out.e = measure_restitution(s, [&](System& sys) { integ->step(sys, *engine); }, spec.d, 100000000);
  } catch (const std::runtime_error& e) {  // the guard (InstabilityError), or a collision that never ends
    out.failure = e.what();
  }
  if (evals) *evals += integ->force_evaluations;
  return out;
}

// Phase-averaged restitution error (256 phases of the step grid: a single
// collision's error jitters by ~1e-2 with the phase at t_c/14, so fewer phases
// leave a mean dominated by that jitter); fails if any phase fails.
Point restitution_point(Method m, bool clamp, double dt, double tol) {
  BinaryCollisionSpec spec;
  spec.clamp = clamp; spec.speed = 0.1;
  const double eta = contact::eta_for(spec.e, 0.5, spec.k_n);
  const double target = clamp ? contact::restitution_clamped(spec.k_n, eta, 0.5) : contact::restitution(spec.k_n, eta, 0.5);
  const double t_c = contact::contact_time(spec.k_n, eta, 0.5);
  Point pt;
  pt.knob = m == Method::dopri5 ? tol : dt; pt.dt = dt;
  long long evals = 0;
  double sum = 0.0;
  const int phases = 256;
  const auto t0 = std::chrono::steady_clock::now();
  double T = 0.0;
  for (int k = 0; k < phases; ++k) {
    spec.gap = spec.speed * dt * (0.5 + k) / phases;
    const auto r = collide(m, spec, dt, tol, &evals);
    if (!r.failure.empty()) { pt.failure = r.failure; break; }
    sum += r.e;
    T += t_c + spec.gap / spec.speed;
  }
  if (pt.failure.empty()) pt.error = std::abs(sum / phases - target);
  pt.evals_per_time = double(evals) / std::max(T, t_c);
  pt.wall_per_time = seconds_since(t0) / std::max(T, t_c);
  return pt;
}

// ---- problems 2-4: the paper's scene from a replica start checkpoint -------
// (2) elastic dense packing: e = 1 (no dashpot), V_d = 0, over T = 10: |E(T) - E(0)| / K(0).
// (3) driven stick-slip: the checkpoint's physics, V_d = 0.01, over T = 50: |residual| / (D + W_drive).
// (4) a replica: V_d = 0, from t_c: K(t) against a converged run (replica_deviation).
struct Scene {
  Checkpoint c;
  double t_s = 0.0;
};

System scene_system(const Scene& sc, double e, double V_d) {
  System s = sc.c.system;  // the clock re-origins itself at the first step of another dt
  Params P = sc.c.params;
  P.contact.e = e;
  s.contact = contact_model_for(P);
  s.V_d = V_d;
  return s;
}

template <class Observe>
void run_scene(System& s, Integrator& integ, double T, Observe observe, double sample_every) {
  const double dt = integ.config().dt;
  auto engine = make_engine("cell_list", EngineConfig{s.box, s.contact});
  integ.invalidate();  // the contact law may have changed: forces recomputed before use
  const long long n = std::llround(T / dt), every = std::max<long long>(1, std::llround(sample_every / dt));
  for (long long k = 1; k <= n; ++k) {
    integ.step(s, *engine);
    if (k % every == 0 || k == n) {
      integ.synchronize(s, *engine);
      observe(s);
    }
  }
}

Point packing_point(const Scene& sc, Method m, double dt, double tol) {
  const double T = 10.0;
  System s = scene_system(sc, 1.0, 0.0);
  auto integ = make_integrator(m, StepConfig{dt, 0.1}, tol);
  return measure(m == Method::dopri5 ? tol : dt, dt, T, *integ, [&] {
    auto engine = make_engine("cell_list", EngineConfig{s.box, s.contact});
    evaluate_forces(s, *engine);
    reset_ledger(s);
    const double K0 = kinetic_energy_grains(s);
    double worst = 0.0;
    run_scene(s, *integ, T, [&](const System& x) { worst = std::max(worst, std::abs(ledger(x).residual)); }, 0.5);
    return worst / K0;
  });
}

Point driven_point(const Scene& sc, Method m, double dt, double tol) {
  const double T = 50.0;
  System s = scene_system(sc, sc.c.params.contact.e, sc.c.params.drive.V_d);
  auto integ = make_integrator(m, StepConfig{dt, 0.1}, tol);
  return measure(m == Method::dopri5 ? tol : dt, dt, T, *integ, [&] {
    auto engine = make_engine("cell_list", EngineConfig{s.box, s.contact});
    evaluate_forces(s, *engine);
    reset_ledger(s);
    double worst = 0.0;
    run_scene(s, *integ, T, [&](const System& x) { worst = std::max(worst, std::abs(ledger(x).residual)); }, 0.5);
    const Ledger l = ledger(s);
    return worst / (l.D + l.W_drive);
  });
}

// The replica's K(t) sampled every 0.1 from t_c over 100 time units.
std::vector<double> replica_K(const Scene& sc, Integrator& integ) {
  System s = scene_system(sc, sc.c.params.contact.e, 0.0);
  auto engine = make_engine("cell_list", EngineConfig{s.box, s.contact});
  evaluate_forces(s, *engine);
  std::vector<double> K;
  run_scene(s, integ, 100.0, [&](const System& x) { K.push_back(kinetic_energy_grains(x)); }, 0.1);
  return K;
}

// Two deviations from the converged curve: over the first time unit after
// t_c (rms of K / K_ref - 1 over 10 samples: the trajectories are still close,
// so this converges with dt; by 5 time units even rk4 at dt/8 sits at a
// floor of 5e-3, the chaos of the pile amplifying round-off), and over
// [t_c + 1, t_c + 100] in log bins of tau
// (max of |<K> / <K_ref> - 1|: chaos has separated the trajectories, this is
// the statistical floor no dt removes).
struct ReplicaDeviation { double early = NAN, late = NAN; };
ReplicaDeviation replica_deviation(const Scene& sc, const std::vector<double>& K, const std::vector<double>& K_ref) {
  ReplicaDeviation d;
  const std::size_t n = std::min(K.size(), K_ref.size()), n_early = 10;
  double sum2 = 0.0;
  for (std::size_t i = 0; i < std::min(n, n_early); ++i) sum2 += std::pow(K[i] / K_ref[i] - 1.0, 2);
  d.early = std::sqrt(sum2 / double(std::min(n, n_early)));
  const double tau0 = sc.c.system.t - sc.t_s;
  std::vector<double> a(40, 0.0), b(40, 0.0);
  for (std::size_t i = n_early; i < n; ++i) {
    const int bin = int(std::floor(10.0 * std::log10(tau0 + 0.1 * double(i + 1))));
    if (bin >= 0 && bin < 40) { a[std::size_t(bin)] += K[i]; b[std::size_t(bin)] += K_ref[i]; }
  }
  d.late = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (b[k] > 0) d.late = std::max(d.late, std::abs(a[k] / b[k] - 1.0));
  return d;
}

std::pair<Point, Point> replica_points(const Scene& sc, const std::vector<double>& K_ref, Method m, double dt, double tol) {
  auto integ = make_integrator(m, StepConfig{dt, 0.1}, tol);
  ReplicaDeviation d;
  Point early = measure(m == Method::dopri5 ? tol : dt, dt, 100.0, *integ, [&] {
    d = replica_deviation(sc, replica_K(sc, *integ), K_ref);
    return d.early;
  });
  Point late = early;
  late.error = d.late;
  return {early, late};
}

// The largest dt (in units of the grain-grain t_c) at which the elastic or
// damped dense packing runs 10 time units without the instability guard
// firing, by bisection; the guard's message at the smallest failing dt.
json packing_stability(const Scene& sc, Method m, double e) {
  const double t_c = contact::contact_time(1000.0, contact::eta_for(0.88, 0.5, 1000.0), 0.5);
  auto fails = [&](double f, std::string* why) {
    System s = scene_system(sc, e, 0.0);
    auto integ = make_integrator(m, StepConfig{f * t_c, 0.1}, 1e-6);
    try {
      auto engine = make_engine("cell_list", EngineConfig{s.box, s.contact});
      evaluate_forces(s, *engine);
      run_scene(s, *integ, 10.0, [](const System&) {}, 1.0);
    } catch (const InstabilityError& err) {
      *why = std::string(err.what()).substr(0, std::string(err.what()).find(". Likely"));
      return true;
    }
    return false;
  };
  double lo = 0.05, hi = 3.0;
  std::string why;
  if (!fails(hi, &why)) return {{"stable_up_to", hi}, {"fails_from", nullptr}, {"guard_message", "none up to 3 t_c"}};
  std::string why_hi = why;
  for (int it = 0; it < 10; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (fails(mid, &why)) { hi = mid; why_hi = why; } else lo = mid;
  }
  return {{"stable_up_to", lo}, {"fails_from", hi}, {"guard_message", why_hi}};
}

// ---- stability map -----------------------------------------------------------
// A method is stable at dt = f t_c on a contact if its binary collision at
// speed 1 (4 phases) ends without the guard firing and with |e - e_target| <= 10%.
bool stable_at(Method m, bool plate, double e, double f, std::string* why, bool guard_only = false) {
  BinaryCollisionSpec spec;
  spec.e = e; spec.against_plate = plate; spec.speed = 1.0;
  const double m_eff = plate ? 1.0 : 0.5;
  const double eta = contact::eta_for(e, m_eff, spec.k_n);
  const double t_c = contact::contact_time(spec.k_n, eta, m_eff), dt = f * t_c;
  const double target = contact::restitution(spec.k_n, eta, m_eff);
  for (int k = 0; k < 4; ++k) {
    spec.gap = spec.speed * dt * (0.5 + k) / 4;
    const auto r = collide(m, spec, dt, 1e-6);
    if (!r.failure.empty()) { *why = "guard: " + r.failure.substr(0, r.failure.find(". Likely")); return false; }
    if (!guard_only && !(std::abs(r.e - target) <= 0.1 * target)) { *why = "restitution error " + std::to_string(r.e - target); return false; }
  }
  return true;
}

json stability_map(const Scene& sc) {
  json out = json::array();
  for (const auto& info : methods()) {
    for (double e : {0.88, 1.0}) {
      json j = packing_stability(sc, info.method, e);
      j["method"] = info.name; j["contact"] = "dense packing"; j["e"] = e;
      out.push_back(j);
    }
  }
  for (const auto& info : methods())
    for (bool plate : {false, true})
      for (double e : {0.5, 0.88, 1.0}) {
        double lo = 0.01, hi = 2.0;  // in units of t_c
        std::string why_hi, why;
        if (stable_at(info.method, plate, e, hi, &why)) {
          out.push_back({{"method", info.name}, {"contact", plate ? "grain-plate" : "grain-grain"}, {"e", e},
                         {"stable_up_to", hi}, {"fails_from", nullptr}, {"failure", "none up to 2 t_c"}});
          continue;
        }
        why_hi = why;
        for (int it = 0; it < 14; ++it) {  // bracket to 2^-14 of the range
          const double mid = 0.5 * (lo + hi);
          if (stable_at(info.method, plate, e, mid, &why)) lo = mid; else { hi = mid; why_hi = why; }
        }
        // Where the instability guard itself fires (the failure above may be the restitution criterion).
        double glo = lo, ghi = 2.0;
        std::string gwhy = "none up to 2 t_c";
        if (!stable_at(info.method, plate, e, ghi, &why, true)) {
          gwhy = why;
          for (int it = 0; it < 14; ++it) {
            const double mid = 0.5 * (glo + ghi);
            if (stable_at(info.method, plate, e, mid, &why, true)) glo = mid; else { ghi = mid; gwhy = why; }
          }
        }
        out.push_back({{"method", info.name}, {"contact", plate ? "grain-plate" : "grain-grain"}, {"e", e},
                       {"stable_up_to", lo}, {"fails_from", hi}, {"failure", why_hi},
                       {"guard_fires_from", gwhy == "none up to 2 t_c" ? json(nullptr) : json(ghi)}, {"guard_message", gwhy}});
      }
  return out;
}

// ---- single precision --------------------------------------------------------
// A rattler crossing its cage: a grain of speed v bouncing between two walls
// (linear springs k_n, gap 0.1 d) at position x0, positions stored as Real,
// velocities and forces in double, velocity Verlet at dt. Returns the ratio
// K(T) / K(0) after the given time (elastic walls: exactly 1 in exact arithmetic
// up to the integrator's O(dt^2) bounded oscillation) and the mean |speed| / v
// during free flight.
template <class Real>
std::pair<double, double> cage_run(double x0, double v, double dt, double T) {
  const double k = 1000.0, half_gap = 0.05, m = 1.0;
  Real x = Real(x0);
  double vel = v;
  auto force = [&](Real xr) {
    const double d = double(xr) - x0;  // position relative to the cage centre, as the engine would compute it
    if (d > half_gap) return -k * (d - half_gap);
    if (d < -half_gap) return -k * (d + half_gap);
    return 0.0;
  };
  double f = force(x), path = 0.0;
  const long long n = std::llround(T / dt);
  for (long long i = 0; i < n; ++i) {
    vel += 0.5 * dt / m * f;
    const Real x_new = Real(double(x) + dt * vel);  // the position update rounded to Real
    path += std::abs(double(x_new) - double(x));
    x = x_new;
    f = force(x);
    vel += 0.5 * dt / m * f;
  }
  return {vel * vel / (v * v), path / (T * v)};
}

json precision_experiment() {
  json out = json::array();
  for (double x0 : {0.5, 10.0})
    for (double v : {1e-2, 1e-3, 1e-4, 1e-5}) {
      const double T = 20.0 * 0.1 / v;  // ~20 crossings of the cage
      const auto d = cage_run<double>(x0, v, dt_paper, T);
      const auto f = cage_run<float>(x0, v, dt_paper, T);
      out.push_back({{"x0", x0}, {"v", v}, {"T", T}, {"K_ratio_double", d.first}, {"K_ratio_float", f.first},
                     {"path_speed_double", d.second}, {"path_speed_float", f.second}});
    }
  return out;
}

// dt = 0.1 / n: every dt divides the replica's sampling interval 0.1, so all
// runs sample K at the same instants; n = 20 is the paper's 5e-3 (t_c / 14).
std::vector<double> dt_sweep(bool quick) {
  std::vector<double> out;
  for (int n : quick ? std::vector<int>{10, 20, 40} : std::vector<int>{10, 14, 20, 28, 40, 56, 80}) out.push_back(0.1 / n);
  return out;
}
const std::vector<double> tolerances = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7};

}  // namespace

int main(int argc, char** argv) {
  std::string start = std::string(GRANREF_SOURCE_DIR) + "/validation/campaign/paper/replicas/s0003-d10-q1.start.ckpt";
  std::string out_path = "accuracy.json";
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--start" && i + 1 < argc) start = argv[++i];
    else if (a == "--out" && i + 1 < argc) out_path = argv[++i];
    else if (a == "--quick") quick = true;
    else { std::fprintf(stderr, "usage: %s [--start CKPT] [--out FILE.json] [--quick]\n", argv[0]); return 2; }
  }
  const auto wall0 = std::chrono::steady_clock::now();
  Scene sc;
  try {
    sc.c = load_checkpoint(start);
    sc.t_s = sc.c.protocol.at("slip").at("t_s").get<double>();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "work_precision: %s\n", e.what());
    return 2;
  }
  const double t_c_gg = contact::contact_time(1000.0, contact::eta_for(0.88, 0.5, 1000.0), 0.5);
  json J = {{"t_c_grain_grain", t_c_gg}, {"dt_paper", dt_paper}, {"start", start}};
  for (const auto& info : methods())
    J["methods"].push_back({{"name", info.name}, {"order_conservative", info.order_conservative},
                            {"order_damped", info.order_damped}, {"evaluations_per_step", info.evaluations_per_step},
                            {"assumes", info.assumes}});
  // The converged replica curve: rk4 at dt = t_c / 112 (dt_paper / 8).
  std::fprintf(stderr, "reference K(t): rk4 at dt = %g\n", 0.1 / 160);
  auto ref_integ = make_integrator(Method::rk4, StepConfig{0.1 / 160, 0.1});
  const auto K_ref = replica_K(sc, *ref_integ);
  J["replica_K_ref_every_0.1"] = K_ref;

  for (const auto& info : methods()) {
    const Method m = info.method;
    std::vector<std::pair<double, double>> knobs;  // (dt, tol)
    if (m == Method::dopri5) for (double tol : tolerances) knobs.push_back({dt_paper, tol});
    else for (double dt : dt_sweep(quick)) knobs.push_back({dt, 1e-6});
    json& jm = J["results"][info.name];
    for (const auto& [dt, tol] : knobs) {
      std::fprintf(stderr, "%s dt = %g tol = %g (%.0f s)\n", info.name, dt, tol, seconds_since(wall0));
      jm["restitution"].push_back(to_json(restitution_point(m, false, dt, tol)));
      jm["restitution_clamped"].push_back(to_json(restitution_point(m, true, dt, tol)));
      jm["packing_energy_drift"].push_back(to_json(packing_point(sc, m, dt, tol)));
      jm["driven_ledger_residual"].push_back(to_json(driven_point(sc, m, dt, tol)));
      const auto [early, late] = replica_points(sc, K_ref, m, dt, tol);
      jm["replica_K_deviation"].push_back(to_json(early));
      jm["replica_K_chaotic"].push_back(to_json(late));
    }
  }
  std::fprintf(stderr, "stability map (%.0f s)\n", seconds_since(wall0));
  J["stability"] = stability_map(sc);
  std::fprintf(stderr, "single precision (%.0f s)\n", seconds_since(wall0));
  J["precision"] = precision_experiment();
  J["wall_seconds"] = seconds_since(wall0);
  const std::string tmp = out_path + ".tmp";
  { std::ofstream f(tmp); f << J.dump(1) << "\n"; if (!f) { std::fprintf(stderr, "cannot write %s\n", tmp.c_str()); return 1; } }
  std::rename(tmp.c_str(), out_path.c_str());
  std::fprintf(stderr, "wrote %s in %.0f s\n", out_path.c_str(), seconds_since(wall0));
}
