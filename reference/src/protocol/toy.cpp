#include "granref/protocol/toy.hpp"

#include <cmath>
#include <stdexcept>

#include <filesystem>

#include <gsl/gsl_cdf.h>

#include "granref/io/output.hpp"
#include "granref/core/system.hpp"
#include "granref/engine/reference_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/observe/log_bins.hpp"
#include "granref/protocol/cadence.hpp"
#include "granref/scene/toy_cage.hpp"

namespace granref {

ToyResult run_toy(const ToySpec& spec) {
  const ToyCageSpec cage{spec.dimension, spec.gap, spec.v0, spec.e, spec.eps, spec.k_n, spec.soft, spec.seed};
  System s = toy_cage(cage);
  const std::vector<std::array<double, 3>> sites = toy_cage_sites(cage);
  const double d = s.contact.d, m = s.m;

  ToyResult r;
  r.spec = spec;
  // t_c and dt from the grain against a fixed cage grain (m_eff = m), also for the soft cage (whose grains are tethered)
  const double eta = s.contact.eta_of(Body::grain, Body::fixed);
  r.t_c = contact::contact_time(spec.k_n, eta, m);
  r.dt = r.t_c / spec.steps_per_contact;
  ReferenceEngine engine({s.box, s.contact});
  const StepConfig cfg{r.dt, 0.1};
  LogBins bins(spec.bins_per_decade, {"t", "K", "coll"});
  auto K_rattler = [&] { return 0.5 * m * (s.p.vx[0] * s.p.vx[0] + s.p.vy[0] * s.p.vy[0] + s.p.vz[0] * s.p.vz[0]); };
  auto rattler_in_contact = [&] {
    for (std::size_t j = 1; j < s.p.size(); ++j) {
      const double dx = s.p.x[j] - s.p.x[0], dy = s.p.y[j] - s.p.y[0], dz = s.p.z[j] - s.p.z[0];
      if (dx * dx + dy * dy + dz * dz < d * d) return true;
    }
    return false;
  };
  // Tethers of the soft cage: F = -k (x - site) - eta_t v on each cage grain,
  // added to the contact forces at every evaluation (with the half-step
  // velocities, like the dashpot); velocity Verlet integrates all 13 grains.
  if (spec.soft)
    s.external_forces = [&spec, &sites](System& sys) {
      Particles& q = sys.p;
      for (std::size_t i = 1; i < q.size(); ++i) {
        q.fx[i] += -spec.k_tether * (q.x[i] - sites[i - 1][0]) - spec.eta_tether * q.vx[i];
        q.fy[i] += -spec.k_tether * (q.y[i] - sites[i - 1][1]) - spec.eta_tether * q.vy[i];
        q.fz[i] += -spec.k_tether * (q.z[i] - sites[i - 1][2]) - spec.eta_tether * q.vz[i];
      }
    };
  evaluate_forces(s, engine);
  bool in_contact = false;
  ToyCollision current{};
  double K_prev = K_rattler();
  const long long n_steps = std::llround(spec.t_max / r.dt);
  Cadence cadence(r.dt);
  cadence.each_step([&](long long) {
    const double t = s.t, K = K_rattler();
    const bool now = rattler_in_contact();
    if (now && !in_contact) { current.t_onset = t; current.K_before = K_prev; }
    if (!now && in_contact) {
      current.t_end = t;
      current.K_after = K;
      r.collisions.push_back(current);
      bins.add(t, 2, 1.0);
    }
    in_contact = now;
    bins.add(t, 0, t);
    bins.add(t, 1, K);
    K_prev = K;
  });
  long long k = 0;
  cadence.run(k, n_steps, [&] { velocity_verlet_step(s, engine, cfg); });
  for (int b : bins.bins()) {
    const auto st = bins.stat(b, 1);
    if (st.n == 0) continue;
    r.t_lo.push_back(bins.lower_edge(b));
    r.t_hi.push_back(bins.upper_edge(b));
    r.t_mean.push_back(bins.stat(b, 0).mean);
    r.K.push_back(st.mean);
    r.n_coll.push_back(double(bins.stat(b, 2).n));
  }
  for (std::size_t i = 1; i < s.p.size(); ++i)
    r.K_cage_end += 0.5 * m * (s.p.vx[i] * s.p.vx[i] + s.p.vy[i] * s.p.vy[i] + s.p.vz[i] * s.p.vz[i]);
  return r;
}

double toy_fit_start(const ToyResult& r, double bound) {
  const double K0 = 0.5 * r.spec.v0 * r.spec.v0, lambda0 = 1 - r.spec.e * r.spec.e;
  for (const auto& c : r.collisions)
    if (r.spec.eps * lambda0 * std::pow(c.K_before / K0, r.spec.eps) <= bound) return c.t_end;
  return r.collisions.empty() ? 0.0 : r.collisions.back().t_end;
}

ToyFit fit_toy(const ToyResult& r, double t_from) {
  ToyFit f;
  if (r.collisions.empty()) throw std::runtime_error("toy: no collision happened (t_max too short)");
  const double t0 = std::max(t_from, r.collisions.front().t_end);
  std::vector<double> t, K;
  for (std::size_t i = 0; i < r.t_mean.size(); ++i)
    if (r.t_lo[i] >= t0 && r.K[i] > 0) { t.push_back(r.t_mean[i]); K.push_back(r.K[i]); }
  if (t.size() < 6) throw std::runtime_error("toy: fewer than 6 bins after the first collision");
  f.decay = analysis::fit_decay(t, K);
  f.psi = f.decay.psi;
  f.se_psi = f.decay.se_psi;
  // Collision rate from the flights: the flight after collision k lasts
  // t_onset(k+1) - t_end(k) at the constant energy K_after(k); the rate's
  // exponent is minus the slope of ln(flight) on ln K. (Counting collisions
  // per bin instead biases the slope: E[ln N] < ln E[N] for the few
  // collisions of a late bin.)
  std::vector<double> lK, lrate;
  for (std::size_t k = 0; k + 1 < r.collisions.size(); ++k) {
    const auto& c = r.collisions[k];
    const double flight = r.collisions[k + 1].t_onset - c.t_end;
    if (c.t_end >= t0 && flight > 0 && c.K_after > 0) {
      lK.push_back(std::log(c.K_after));
      lrate.push_back(-std::log(flight));
    }
  }
  if (lrate.size() >= 3) f.rate_vs_K = analysis::fit_line(lK, lrate);
  std::vector<double> x, y;
  for (const auto& c : r.collisions)
    if (c.t_end >= t0 && c.K_before > c.K_after && c.K_after > 0) {
      x.push_back(std::log(c.K_before));
      y.push_back(std::log(c.K_before - c.K_after));
    }
  if (x.size() >= 3) f.loss_vs_K = analysis::fit_line(x, y);
  return f;
}

nlohmann::json toy_json(const ToyResult& r, const ToyFit& f) {
  const auto& s = r.spec;
  return {{"spec", {{"dimension", s.dimension}, {"gap", s.gap}, {"v0", s.v0}, {"e", s.e}, {"eps", s.eps},
                    {"k_n", s.k_n}, {"steps_per_contact", s.steps_per_contact}, {"t_max", s.t_max},
                    {"soft", s.soft}, {"k_tether", s.k_tether}, {"eta_tether", s.eta_tether}, {"seed", s.seed}}},
          {"dt", r.dt}, {"t_c", r.t_c}, {"n_collisions", r.collisions.size()},
          {"psi", f.psi}, {"se_psi", f.se_psi}, {"psi_expected", 2.0 / (1.0 + 2.0 * s.eps)},
          {"decay", {{"A", f.decay.A}, {"psi", f.decay.psi}, {"t0", f.decay.t0}, {"rms_log", f.decay.rms_log},
                     {"n_bins", f.decay.n}}},
          {"collision_rate_exponent", f.rate_vs_K.c1}, {"se_collision_rate_exponent", f.rate_vs_K.se_c1},
          {"loss_exponent", f.loss_vs_K.c1}, {"se_loss_exponent", f.loss_vs_K.se_c1},
          {"epsilon_measured", f.loss_vs_K.c1 - 1.0}, {"K_cage_end", r.K_cage_end}};
}

void write_toy_outputs(const ToyResult& r, const ToyFit& f, const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  TsvWriter bins((fs::path(dir) / "toy.bins.tsv").string(),
                 {"granref " GRANREF_VERSION " toy: the rattler's kinetic energy on log bins of t; "
                  "n_coll = collisions ending in the bin"},
                 {"t_lo", "t_hi", "t_mean", "K", "n_coll"});
  for (std::size_t i = 0; i < r.t_mean.size(); ++i) bins.row({r.t_lo[i], r.t_hi[i], r.t_mean[i], r.K[i], r.n_coll[i]});
  bins.commit();
  TsvWriter coll((fs::path(dir) / "toy.collisions.tsv").string(),
                 {"granref " GRANREF_VERSION " toy: every collision of the rattler"},
                 {"index", "t_onset", "t_end", "K_before", "K_after"});
  for (std::size_t i = 0; i < r.collisions.size(); ++i) {
    const auto& c = r.collisions[i];
    coll.row({double(i), c.t_onset, c.t_end, c.K_before, c.K_after});
  }
  coll.commit();
  write_json_atomic((fs::path(dir) / "toy.json").string(), toy_json(r, f));
}

ToyEnsemble toy_ensemble(const ToySpec& spec, int n) {
  if (n < 2) throw std::invalid_argument("toy: an ensemble needs at least 2 seeds");
  ToyEnsemble e;
  for (int k = 0; k < n; ++k) {
    ToySpec s = spec;
    s.seed = spec.seed + std::uint64_t(k);
    const ToyResult r = run_toy(s);
    e.psi.push_back(fit_toy(r, toy_fit_start(r)).psi);
  }
  double sum = 0.0, sum2 = 0.0;
  for (double p : e.psi) sum += p;
  e.mean = sum / n;
  for (double p : e.psi) sum2 += (p - e.mean) * (p - e.mean);
  const double sem = std::sqrt(sum2 / (n - 1) / n);
  e.half_width_95 = gsl_cdf_tdist_Pinv(0.975, n - 1) * sem;
  return e;
}

}  // namespace granref
