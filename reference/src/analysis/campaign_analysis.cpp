#include "granref/analysis/campaign_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "granref/analysis/collapse.hpp"
#include "granref/analysis/fits.hpp"
#include "granref/core/errors.hpp"
#include "granref/io/tsv_reader.hpp"

namespace granref::analysis {
namespace fs = std::filesystem;

namespace {

struct Replica {
  std::string id;
  int slip = 0;
  double delta = 0, Q = 1, K_share = 0, fraction = 0;
  double cage_median = NAN;             // median free volume of the rattlers' cages at the end (if measured)
  int slips_during = 0;
  double tau_last_slip = 0;             // end of the last slip during the replica, in tau (0: none)
  double tau_fit_from = 0;
  Curve curve;                          // (tau_mean, K) from tau_min on
  CurvePoints rattlers, backbone, sigma_U;  // K_rattlers, K_backbone, sigma_U on the same bins (where positive)
  std::vector<double> tau_dk, dK, K_dk, n_coll;  // per-interval loss
  Eq1Fit fit;
  bool fitted = false;
  bool usable = false;                  // enough bins and not excluded: joins the joint fit and the collapses
  PowerLawFit power;                    // one power law over the same bins (always; the fallback)
  Crossover crossover;                  // psi(tau), psi early and late, tau_x
  Crossover backbone_x, sigma_U_x;      // tau_b and tau_sigma (the backbone windows)
  std::string why_not;
};

nlohmann::json running_json(const RunningExponent& r) {
  return {{"tau", r.tau}, {"psi", r.psi}, {"se", r.se}, {"n", r.n}};
}
nlohmann::json crossover_json(const Crossover& c) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"psi_early", num(c.psi_early)}, {"se_psi_early", num(c.se_psi_early)},
                      {"psi_late", num(c.psi_late)}, {"se_psi_late", num(c.se_psi_late)},
                      {"psi_early_window", num(c.psi_early_window)}, {"se_psi_early_window", num(c.se_psi_early_window)},
                      {"tau_x", num(c.tau_x)},
                      {"se_ln_tau_x", num(c.se_ln_tau_x)}, {"tau_x_upper_bound", c.tau_x_upper_bound},
                      {"why_not", c.why_not},
                      {"running_exponent", running_json(c.curve)}};
  return j;
}
// tau_x as the table prints it: "<= " where psi is past midway from the first
// centre on (an upper bound, not a crossing).
std::string tau_x_text(const Crossover& c, const char* error_label) {
  if (!std::isfinite(c.tau_x)) return "none (" + c.why_not + ")";
  if (c.tau_x_upper_bound) return fmt::format("<= {:.4g} (psi past midway from the first centre)", c.tau_x);
  return fmt::format("{:.4g} ({} +- {:.2g})", c.tau_x, error_label, c.se_ln_tau_x);
}
nlohmann::json verdict_json(const EarlyRegimeVerdict& v) {
  return {{"plateau_decades", v.plateau_decades}, {"plateau_from", v.plateau_from}, {"plateau_to", v.plateau_to},
          {"psi_max_after_tau_x", std::isfinite(v.psi_max_after_tau_x) ? nlohmann::json(v.psi_max_after_tau_x)
                                                                        : nlohmann::json(nullptr)},
          {"plateau", v.plateau}, {"crossover_in_range", v.crossover_in_range}, {"rises", v.rises},
          {"meets", v.meets}};
}

nlohmann::json fit_json(const Eq1Fit& f) {
  return {{"A", f.value.A}, {"psi1", f.value.psi1}, {"psi2", f.value.psi2}, {"tau_c", f.value.tau_c},
          {"se_A", f.se.A}, {"se_psi1", f.se.psi1}, {"se_psi2", f.se.psi2}, {"se_tau_c", f.se.tau_c},
          {"rms_log", f.rms_log}, {"dof", f.dof}, {"converged", f.converged}};
}

// Slope of ln(loss) on ln K over the bins with tau in [lo, hi).
nlohmann::json loss_slope(const Replica& r, double lo, double hi, bool per_collision) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < r.tau_dk.size(); ++i) {
    if (r.tau_dk[i] < lo || r.tau_dk[i] >= hi || !(r.dK[i] < 0) || !(r.K_dk[i] > 0)) continue;
    double loss = -r.dK[i];
    if (per_collision) {
      if (!(r.n_coll[i] > 0)) continue;
      loss /= r.n_coll[i];
    }
    x.push_back(std::log(r.K_dk[i]));
    y.push_back(std::log(loss));
  }
  if (x.size() < 3) return nullptr;
  const LineFit f = fit_line(x, y);
  // Per interval: loss ~ K^(3/2 + eps) (consistent reading) or K^(1 + eps) (the paper's reading of Fig. 4).
  const double eps = per_collision ? f.c1 - 1.0 : f.c1 - 1.5;
  nlohmann::json j = {{"n_bins", f.n}, {"slope", f.c1}, {"se_slope", f.se_c1}, {"epsilon", eps},
                      {"psi_predicted", 2.0 / (1.0 + 2.0 * eps)}};
  if (!per_collision) {
    j["epsilon_paper_reading"] = f.c1 - 1.0;
    j["psi_predicted_paper_reading"] = 2.0 / (1.0 + 2.0 * (f.c1 - 1.0));
  }
  return j;
}

// What a group of curves shows when no tau_c is set by the data (collapse.hpp
// why_tau_c_undetermined): one power law shared by the curves (psi common,
// B_k each) is their model without a crossover; the raw curves' spread is
// judged against the noise floor it leaves (p = 1 + 1/m parameters per curve).
nlohmann::json raw_collapse_json(const std::vector<Curve>& curves, nlohmann::json j) {
  const JointPowerLaw pl = fit_power_law_joint(curves);
  const double m = double(curves.size());
  std::vector<Eq1Params> models;
  for (double B : pl.B) models.push_back({B, pl.psi, pl.psi, INFINITY});  // Eq. 1 with tau_c -> infinity
  const double raw = raw_spread(curves);
  const NoiseFloor noise = noise_floor(curves, models, 1.0 + 1.0 / m, std::vector<double>(curves.size(), 1.0), 0.0);
  j.update({{"power_law", {{"psi", pl.psi}, {"se_psi", pl.se_psi}, {"B", pl.B}, {"se_ln_B", pl.se_ln_B}, {"rms_log", pl.rms_log}, {"n_bins", pl.n}}},
            {"raw_spread", raw}, {"noise_floor", noise.floor}, {"noise_bound", noise.bound},
            {"noise_points", noise.n_points}, {"verdict", raw_verdict(raw, noise)}});
  return j;
}

// Eq. 2's collapse of a group of curves, each with its Eq. 1 model (its own
// fit, or its share of a joint fit: params_per_curve = 4, or 2 + 2/m), and
// the noise floor those models leave (collapse.hpp). `undetermined` says why
// the models' tau_c are not set by the data ("" when they are): then only
// the raw curves are judged (raw_collapse_json).
nlohmann::json collapse_json(const std::vector<const Replica*>& group, double alpha_derived,
                             const std::vector<Eq1Params>& models, double params_per_curve,
                             const std::string& undetermined) {
  std::vector<Curve> curves;
  std::vector<double> tau_c;
  std::vector<std::string> ids;
  for (std::size_t k = 0; k < group.size(); ++k) {
    curves.push_back(group[k]->curve);
    tau_c.push_back(models[k].tau_c);
    ids.push_back(group[k]->id);
  }
  nlohmann::json j = {{"replicas", ids}};
  try {
    if (!undetermined.empty()) {
      j["tau_c_not_determined"] = undetermined;
      return raw_collapse_json(curves, j);
    }
    const Collapse derived = collapse_quality(curves, tau_c, alpha_derived);
    const double alpha_fit = fit_alpha(curves, tau_c);
    const Collapse fitted = collapse_quality(curves, tau_c, alpha_fit);
    const NoiseFloor noise = noise_floor(curves, models, params_per_curve, tau_c, alpha_derived);
    const NoiseFloor noise_fit = noise_floor(curves, models, params_per_curve, tau_c, alpha_fit);
    j.update({{"raw_spread", derived.raw_spread}, {"alpha_derived", alpha_derived},
              {"rescaled_spread_alpha_derived", derived.rescaled_spread},
              {"quality_alpha_derived", derived.quality}, {"alpha_fitted", alpha_fit},
              {"rescaled_spread_alpha_fitted", fitted.rescaled_spread},
              {"quality_alpha_fitted", fitted.quality}, {"noise_floor", noise.floor},
              {"noise_bound", noise.bound}, {"noise_points", noise.n_points},
              {"verdict_alpha_derived", collapse_verdict(derived, noise)},
              {"verdict_alpha_fitted", collapse_verdict(fitted, noise_fit)}});
    j["verdict"] = j["verdict_alpha_derived"];
  } catch (const std::exception& e) {
    j["error"] = e.what();
  }
  return j;
}

}  // namespace

// The few lines the main job ends with: what these replicas show against
// what the paper reports (ranges over the replicas; "-" when not measured).
static std::string against_the_paper(const std::vector<Replica>& reps, const nlohmann::json& out) {
  auto range = [](std::vector<double> v, const char* format_one) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
    if (v.empty()) return std::string("-");
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    const std::string a = fmt::format(fmt::runtime(format_one), *lo), b = fmt::format(fmt::runtime(format_one), *hi);
    return a == b ? a : a + " to " + b;
  };
  std::vector<double> shocks, fraction, share, psi, cages;
  for (const auto& r : reps) {
    shocks.push_back(r.slips_during);
    fraction.push_back(100 * r.fraction);
    share.push_back(100 * r.K_share);
    if (r.usable) psi.push_back(r.power.psi);
    cages.push_back(r.cage_median);
  }
  std::ostringstream o;
  o << fmt::format("\nagainst the paper ({} replicas)                      granref                     paper\n", reps.size());
  o << fmt::format("  slips of the plate during a replica            {:<27} none (it jams)\n", range(shocks, "{:.0f}"));
  o << fmt::format("  rattlers at the end, % of grains               {:<27} < 10\n", range(fraction, "{:.1f}"));
  o << fmt::format("  their share of K at the end, %                 {:<27} most\n", range(share, "{:.0f}"));
  o << fmt::format("  K ~ tau^-psi, one power law over the fit range {:<27} psi1 1.3 (tau < tau_c), psi2 1.8\n",
                   range(psi, "{:.2f}"));
  if (out.contains("joint") && out["joint"].value("converged", false)) {
    auto v = [&](const char* k, const char* se) {  // a standard error beyond the value: not determined
      const double x = out["joint"][k], e = out["joint"][se];
      return std::abs(e) > std::abs(x) ? std::string("undetermined") : fmt::format("{:.2f} +- {:.2f}", x, e);
    };
    o << fmt::format("  joint Eq. 1 fit: psi1, psi2                    {:<27} 1.3, 1.8\n",
                     v("psi1", "se_psi1") + ", " + v("psi2", "se_psi2"));
  }
  o << fmt::format("  median cage free volume of a rattler, d^3      {:<27} ~1e-3 (cage ~ (1 + 1e-3) d^3)\n",
                   range(cages, "{:.2g}"));
  for (const auto& [key, label, paper] : {std::tuple{"backbone_crossover", "backbone crossover tau_b (mean psi)  ", "at tau_c ~ 7000"},
                                          std::tuple{"sigma_U_crossover", "sigma_U crossover (mean psi)         ", "at tau_c (Fig. 6)"}}) {
    std::string at = "-";
    if (out.contains(key)) {
      const auto& c = out[key];
      at = c["tau_x"].is_number() ? fmt::format("{}{:.3g}", c.value("tau_x_upper_bound", false) ? "<= " : "",
                                                c["tau_x"].get<double>())
                                  : std::string("none");
      if (c["se_ln_tau_x"].is_number()) at += fmt::format(" (ln +- {:.2g})", c["se_ln_tau_x"].get<double>());
    }
    o << fmt::format("  {}          {:<27} {}\n", label, at, paper);
  }
  return o.str();
}

namespace {
nlohmann::json analyze(const std::string& dir, const AnalyzeOptions& opt, std::string* table);
}

// The manifest, the replicas' summaries and bins are files other scripts may
// have written or edited: a value of the wrong type or a key missing is bad
// input, named (an InputError), as a table that does not parse is.
nlohmann::json analyze_campaign(const std::string& dir, const AnalyzeOptions& opt, std::string* table) {
  try {
    return analyze(dir, opt, table);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(dir + ": a manifest.json or replica summary that granref analyze cannot read: " + e.what());
  }
}

namespace {

// Load: the manifest's finished replicas, each with its bins cut to the fitted
// range, and its own fits (crossover, one power law, Eq. 1).
std::vector<Replica> load_replicas(const fs::path& root, const nlohmann::json& manifest, const AnalyzeOptions& opt) {
  std::vector<Replica> reps;
  for (const auto& [id, m] : manifest.at("replicas").items()) {
    if (m.value("status", "") != "done") continue;
    Replica r;
    r.id = id;
    r.slip = m.at("slip");
    r.delta = m.at("delta");
    r.Q = m.at("Q");
    r.slips_during = m.value("slips_during", 0);
    r.K_share = m.value("rattler_K_share_end", 0.0);
    r.fraction = m.value("rattler_fraction_end", 0.0);
    if (m.contains("cage_free_volume_median") && m["cage_free_volume_median"].is_number())
      r.cage_median = m["cage_free_volume_median"];
    const Table t = read_tsv((root / "replicas" / (id + ".bins.tsv")).string());
    if (r.slips_during > 0) {  // when did the last one end?
      std::ifstream rj(root / "replicas" / (id + ".json"));
      if (!rj) throw InputError(id + ": the plate slipped during it, but its .json (with the slips) is missing");
      nlohmann::json info;
      rj >> info;
      for (const auto& sl : info.at("plate").at("slips_during_replica"))
        r.tau_last_slip = std::max(r.tau_last_slip, sl.at("t_s").get<double>() - info.at("replica").at("t_s").get<double>());
    }
    const double lo = std::max({opt.tau_min, opt.tau_min_factor * r.delta, opt.quiet_factor * r.tau_last_slip});
    r.tau_fit_from = lo;
    const auto &tau = t.col("tau_mean"), &K_trans = t.col("K"), &n = t.col("n");
    if (opt.with_rotation && !t.data.count("K_rot"))
      throw InputError(id + ": K with rotation asked for, but its bins have no K_rot (a frictionless replica)");
    std::vector<double> K = K_trans;
    if (opt.with_rotation)
      for (std::size_t i = 0; i < K.size(); ++i) K[i] += t.col("K_rot")[i];
    for (std::size_t i = 0; i < t.rows(); ++i)
      if (tau[i] >= lo && K[i] > 0 && n[i] >= 2) {
        r.curve.tau.push_back(opt.from_last_slip ? tau[i] - r.tau_last_slip : tau[i]);
        r.curve.K.push_back(K[i]);
      }
    // The rattlers' and the backbone's K, and sigma_U (over windows of t_ave:
    // a bin with none has n_sigma = 0), on the bins the total K uses.
    auto part = [&](const char* column, const char* count, double min_count, CurvePoints& to) {
      if (!t.data.count(column)) return;
      const auto &v = t.col(column), &c = t.col(count);
      for (std::size_t i = 0; i < t.rows(); ++i)
        if (tau[i] >= lo && v[i] > 0 && c[i] >= min_count) {
          to.tau.push_back(opt.from_last_slip ? tau[i] - r.tau_last_slip : tau[i]);
          to.K.push_back(v[i]);
        }
    };
    part("K_rattlers", "n", 2, r.rattlers);  // as the total K: two samples at least
    part("K_backbone", "n", 2, r.backbone);
    part("sigma_U", "n_sigma", 1, r.sigma_U);
    const std::vector<double> no_counts(t.rows(), NAN);  // bins written without collision counting
    const auto &dK = t.col("dK"), &KdK = t.col("K_dK"), &lo_edge = t.col("tau_lo");
    const auto& nc = t.data.count("n_coll") ? t.col("n_coll") : no_counts;
    for (std::size_t i = 0; i < t.rows(); ++i)
      if (lo_edge[i] >= lo && std::isfinite(dK[i])) {
        r.tau_dk.push_back(tau[i]); r.dK.push_back(dK[i]); r.K_dk.push_back(KdK[i]); r.n_coll.push_back(nc[i]);
      }
    r.curve.name = id;
    if (r.slips_during > 0 && opt.exclude_slipping) r.why_not = "the plate slipped during the replica";
    else if (r.curve.tau.size() < 8) r.why_not = "fewer than 8 bins beyond tau_min";
    else {
      r.usable = true;
      r.crossover = crossover_of_curve(r.curve.tau, r.curve.K, opt.windows);
      r.backbone_x = crossover_of_curve(r.backbone.tau, r.backbone.K, opt.backbone_windows);
      r.sigma_U_x = crossover_of_curve(r.sigma_U.tau, r.sigma_U.K, opt.backbone_windows);
      r.power = fit_power_law(r.curve.tau, r.curve.K, 0.0, INFINITY);
      r.fit = fit_eq1(r.curve.tau, r.curve.K);
      r.fitted = r.fit.converged;
      if (!r.fitted)
        r.why_not = fmt::format("Eq. 1 fit did not converge ({}); one power law: psi = {:.3f} +- {:.3f}", r.fit.message,
                                r.power.psi, r.power.se_psi);
    }
    reps.push_back(std::move(r));
  }

  return reps;
}

// Per replica: its JSON record and its row of the table; the usable Q = 1 replicas.
std::vector<const Replica*> replica_records(const std::vector<Replica>& reps, const AnalyzeOptions& opt,
                                            nlohmann::json& out, std::ostringstream& tab) {
  std::vector<const Replica*> q1;
  tab << fmt::format("{:<16} {:>8} {:>6} {:>10} {:>14} {:>14} {:>16} {:>8}  {}\n", "replica", "delta", "Q", "A",
                     "psi1", "psi2", "tau_c", "rms_ln", "note");
  for (const auto& r : reps) {
    nlohmann::json j = {{"id", r.id}, {"slip", r.slip}, {"delta", r.delta}, {"Q", r.Q},
                        {"slips_during", r.slips_during}, {"tau_last_slip", r.tau_last_slip},
                        {"tau_fit_from", r.tau_fit_from}, {"rattler_fraction_end", r.fraction},
                        {"rattler_K_share_end", r.K_share}, {"used", r.fitted}, {"why_not", r.why_not}};
    if (r.power.n > 0)
      j["power_law"] = {{"psi", r.power.psi}, {"se_psi", r.power.se_psi}, {"B", r.power.B}, {"n_bins", r.power.n},
                        {"tau_from", r.curve.tau.front()}, {"tau_to", r.curve.tau.back()}};
    if (r.usable) {
      j["crossover"] = crossover_json(r.crossover);
      j["early_regime"] = verdict_json(early_regime(r.crossover, opt.criterion));
      // tau_b and tau_sigma of this replica alone (no running-exponent curve: analysis.json's mean has it)
      for (const auto& [key, x] : {std::pair{"backbone_crossover", &r.backbone_x}, std::pair{"sigma_U_crossover", &r.sigma_U_x}}) {
        nlohmann::json one = crossover_json(*x);
        one.erase("running_exponent");
        j[key] = one;
      }
    }
    if (r.fitted) {
      j["eq1"] = fit_json(r.fit);
      const double tc = r.fit.value.tau_c;
      j["dissipation"] = {{"per_interval", {{"before_tau_c", loss_slope(r, 0, tc, false)},
                                            {"after_tau_c", loss_slope(r, tc, INFINITY, false)}}},
                          {"per_collision", {{"before_tau_c", loss_slope(r, 0, tc, true)},
                                             {"after_tau_c", loss_slope(r, tc, INFINITY, true)}}}};
      tab << fmt::format("{:<16} {:>8} {:>6} {:>10.3g} {:>7.3f}+-{:<5.3f} {:>7.3f}+-{:<5.3f} {:>9.4g}+-{:<6.2g} {:>8.3f}\n",
                         r.id, r.delta, r.Q, r.fit.value.A, r.fit.value.psi1, r.fit.se.psi1, r.fit.value.psi2,
                         r.fit.se.psi2, r.fit.value.tau_c, r.fit.se.tau_c, r.fit.rms_log);
    } else {
      tab << fmt::format("{:<16} {:>8} {:>6} {:>10} {:>14} {:>14} {:>16} {:>8}  {}\n", r.id, r.delta, r.Q, "-", "-",
                         "-", "-", "-", r.why_not);
    }
    out["replicas"].push_back(j);
    if (r.usable && r.Q == 1.0) q1.push_back(&r);
  }

  return q1;
}

void running_exponent_record(const std::vector<const Replica*>& q1, const AnalyzeOptions& opt, nlohmann::json& out,
                             std::ostringstream& tab) {
  // The running exponent over the Q = 1 replicas that reach into both windows.
  {
    std::vector<CurvePoints> pts;
    std::vector<std::string> ids;
    std::map<double, int> at_delta;  // the Delta most of them share (ties: the smaller), so that curves start alike
    for (const auto* r : q1)
      if (r->crossover.covers_windows) ++at_delta[r->delta];
    double delta = NAN;
    int most = 0;
    for (const auto& [d, k] : at_delta)
      if (k > most) { most = k; delta = d; }
    for (const auto* r : q1)
      if (r->crossover.covers_windows && r->delta == delta) {
        pts.push_back({r->curve.tau, r->curve.K});
        ids.push_back(r->id);
      }
    if (!pts.empty()) {
      const Crossover c = crossover_over_replicas(pts, opt.windows);
      out["running_exponent"] = crossover_json(c);
      out["running_exponent"]["replicas"] = ids;
      out["running_exponent"]["delta"] = delta;
      out["running_exponent"]["windows"] = {{"early", {opt.windows.early_lo, opt.windows.early_hi}},
                                            {"late", {opt.windows.late_lo, opt.windows.late_hi}},
                                            {"width_decades", opt.windows.width_decades}};
      tab << fmt::format("\nrunning exponent over {} Q = 1 replicas at Delta = {:g}: psi on [{:g}, {:g}] = {:.3f} +- {:.3f}, on [{:g}, {:g}] = "
                         "{:.3f} +- {:.3f}; tau_x = {}\n",
                         pts.size(), delta, opt.windows.early_lo, opt.windows.early_hi, c.psi_early, c.se_psi_early,
                         opt.windows.late_lo, opt.windows.late_hi, c.psi_late, c.se_psi_late,
                         tau_x_text(c, "ln tau_x"));
      // The same replicas' rattlers (the total's windows), backbone and
      // sigma_U (the backbone windows): tau_b and tau_sigma.
      const auto& bw = opt.backbone_windows;
      const struct { const char* key; const char* label; CurvePoints Replica::*part; const CrossoverWindows* w; } parts[] = {
          {"rattlers_running_exponent", "rattlers' K", &Replica::rattlers, &opt.windows},
          {"backbone_crossover", "backbone's K", &Replica::backbone, &bw},
          {"sigma_U_crossover", "sigma_U", &Replica::sigma_U, &bw}};
      for (const auto& part : parts) {
        std::vector<CurvePoints> of;
        for (const auto* r : q1)
          if (r->crossover.covers_windows && r->delta == delta) of.push_back(r->*(part.part));
        const Crossover pc = crossover_over_replicas(of, *part.w);
        out[part.key] = crossover_json(pc);
        out[part.key]["windows"] = {{"early", {part.w->early_lo, part.w->early_hi}},
                                    {"late", {part.w->late_lo, part.w->late_hi}},
                                    {"width_decades", part.w->width_decades}};
        tab << fmt::format("  {}: psi on [{:g}, {:g}] = {:.3f} +- {:.3f}, on [{:g}, {:g}] = {:.3f} +- {:.3f}; crossover {}\n",
                           part.label, part.w->early_lo, part.w->early_hi, pc.psi_early, pc.se_psi_early, part.w->late_lo,
                           part.w->late_hi, pc.psi_late, pc.se_psi_late,
                           tau_x_text(pc, "ln"));
      }
    }
  }

}

// The joint fit over the Q = 1 replicas (and, through it, the collapse across slips).
void joint_fit_and_slip_collapse(const std::vector<const Replica*>& q1, nlohmann::json& out, std::ostringstream& tab) {
  // Joint fit over the Q = 1 replicas, and the averages the paper reports.
  if (q1.size() < 2) return;
  std::map<const Replica*, std::size_t> joint_index;  // each Q = 1 curve's place in the joint fit
  {
    std::vector<Curve> curves;
    for (const auto* r : q1) curves.push_back(r->curve);
    const JointFit jf = fit_eq1_joint(curves);
    // The paper's average over slips: over the replicas whose own fit converged.
    double m1 = 0, m2 = 0, s1 = 0, s2 = 0;
    std::size_t nf = 0;
    for (const auto* r : q1) if (r->fitted) { m1 += r->fit.value.psi1; m2 += r->fit.value.psi2; ++nf; }
    if (nf > 0) { m1 /= double(nf); m2 /= double(nf); }
    for (const auto* r : q1) if (r->fitted) { s1 += std::pow(r->fit.value.psi1 - m1, 2); s2 += std::pow(r->fit.value.psi2 - m2, 2); }
    s1 = nf > 1 ? std::sqrt(s1 / double(nf - 1)) : NAN; s2 = nf > 1 ? std::sqrt(s2 / double(nf - 1)) : NAN;
    std::vector<std::string> joint_ids;
    for (const auto* r : q1) joint_ids.push_back(r->id);
    out["joint"] = {{"n_curves", q1.size()}, {"replicas", joint_ids}, {"psi1", jf.psi1}, {"se_psi1", jf.se_psi1},
                    {"psi2", jf.psi2}, {"se_psi2", jf.se_psi2}, {"tau_c", jf.tau_c}, {"se_tau_c", jf.se_tau_c},
                    {"rms_log", jf.rms_log}, {"converged", jf.converged}, {"message", jf.message}};
    out["mean_over_replicas"] = {{"n", nf}, {"psi1", m1}, {"sd_psi1", s1}, {"psi2", m2}, {"sd_psi2", s2}};
    out["joint"]["A"] = jf.A;
    for (std::size_t k = 0; k < q1.size(); ++k) joint_index[q1[k]] = k;
    // A replica without a converged fit of its own gets the loss scaling
    // (Fig. 4) split at its tau_c from the joint fit.
    for (auto& j : out["replicas"])
      for (std::size_t k = 0; k < q1.size(); ++k)
        if (j["id"] == q1[k]->id && !j.contains("dissipation")) {
          const double tc = jf.tau_c[k];
          const Replica& r = *q1[k];
          j["dissipation"] = {{"tau_c_from", "joint fit"},
                              {"per_interval", {{"before_tau_c", loss_slope(r, 0, tc, false)},
                                                {"after_tau_c", loss_slope(r, tc, INFINITY, false)}}},
                              {"per_collision", {{"before_tau_c", loss_slope(r, 0, tc, true)},
                                                 {"after_tau_c", loss_slope(r, tc, INFINITY, true)}}}};
        }
    // A parameter whose standard error exceeds its value is not determined by these curves: say so.
    auto value = [](double v, double se) {
      return fmt::format("{:.3f} +- {:.3f}{}", v, se, std::abs(se) > std::abs(v) ? " (not determined)" : "");
    };
    tab << fmt::format("\njoint fit over {} Q = 1 replicas{}: psi1 = {}, psi2 = {}\n", q1.size(),
                       jf.converged ? "" : " (did not converge)", value(jf.psi1, jf.se_psi1), value(jf.psi2, jf.se_psi2));
    auto sd = [](double x) { return std::isfinite(x) ? fmt::format("sd {:.3f}", x) : std::string("one replica: no sd"); };
    if (nf > 0)
      tab << fmt::format("mean over the {} replica(s) with a converged fit: psi1 = {:.3f} ({}), psi2 = {:.3f} ({}); "
                         "paper 1.3 +- 0.1, 1.8 +- 0.1\n", nf, m1, sd(s1), m2, sd(s2));
    else
      tab << "no replica has a converged Eq. 1 fit of its own (the one-power-law exponents are in the table above)\n";
    const double alpha = alpha_of_psi1(jf.psi1);
    // Across slips (Fig. 5: Delta fixed): one curve per slip at the Delta
    // shared by the most slips (ties: the smaller Delta), so that a slip
    // that also has a Delta set (Figs. 1-2) enters with the Fig. 5 curve.
    std::map<double, std::set<int>> slips_at_delta;
    for (const auto* r : q1) slips_at_delta[r->delta].insert(r->slip);
    double fig5_delta = NAN;
    std::size_t most = 0;
    for (const auto& [delta, slips] : slips_at_delta)  // ascending delta: the first of equals wins
      if (slips.size() > most) { most = slips.size(); fig5_delta = delta; }
    std::map<int, const Replica*> per_slip;
    for (const auto* r : q1)
      if (r->delta == fig5_delta) per_slip[r->slip] = r;
    if (per_slip.size() >= 2) {
      std::vector<const Replica*> g;
      for (const auto& [k, r] : per_slip) g.push_back(r);
      std::vector<Eq1Params> models;
      std::vector<double> tcs, se_tcs;
      for (const auto* r : g) {  // each curve's share of the joint fit
        const std::size_t k = joint_index.at(r);
        models.push_back({jf.A[k], jf.psi1, jf.psi2, jf.tau_c[k]});
        tcs.push_back(jf.tau_c[k]);
        se_tcs.push_back(jf.se_tau_c[k]);
      }
      out["collapse"]["across_slips"] = collapse_json(g, alpha, models, 2.0 + 2.0 / double(q1.size()),
                                                      why_tau_c_undetermined(jf.converged, tcs, se_tcs));
      const auto& c = out["collapse"]["across_slips"];
      if (c.contains("tau_c_not_determined") && !c.contains("error"))
        tab << fmt::format("collapse across {} slips: Eq. 2 not tested, tau_c not determined by the joint fit ({}); "
                           "one power law shared: psi = {:.3f} +- {:.3f}; spreads: raw {:.3g}, noise bound {:.3g} ({})\n",
                           g.size(), c["tau_c_not_determined"].get<std::string>(), c["power_law"]["psi"].get<double>(),
                           c["power_law"]["se_psi"].get<double>(), c["raw_spread"].get<double>(),
                           c["noise_bound"].get<double>(), c["verdict"].get<std::string>());
      else if (!c.contains("error"))
        tab << fmt::format("collapse across {} slips: alpha derived {:.3f} -> quality {:.3g} ({}); alpha fitted {:.3f} -> {:.3g} ({}); "
                           "spreads: raw {:.3g}, noise bound {:.3g}\n",
                           g.size(), alpha, c["quality_alpha_derived"].get<double>(),
                           c["verdict_alpha_derived"].get<std::string>(), c["alpha_fitted"].get<double>(),
                           c["quality_alpha_fitted"].get<double>(), c["verdict_alpha_fitted"].get<std::string>(),
                           c["raw_spread"].get<double>(), c["noise_bound"].get<double>());
    }
  }
}

void loss_scaling_table(nlohmann::json& out, std::ostringstream& tab) {  // (out non-const: "replicas" may be absent)
  // Loss scaling (Fig. 4) per replica (tau_c its own, else the joint fit's): eps from the slopes before and after tau_c.
  auto eps_of = [](const nlohmann::json& w) { return w.is_null() ? std::string("-") : fmt::format("{:.3f}", w["epsilon"].get<double>()); };
  bool header = false;
  for (const auto& j : out["replicas"]) {
    if (!j.contains("dissipation")) continue;
    if (!header) {
      tab << fmt::format("\n{:<16} {:>22} {:>22} {:>22}\n", "eps", "interval (3/2+eps)", "paper reading (1+eps)",
                         "per collision (1+eps)");
      tab << fmt::format("{:<16} {:>11}{:>11} {:>11}{:>11} {:>11}{:>11}\n", "", "before", "after", "before", "after",
                         "before", "after");
      header = true;
    }
    const auto& d = j["dissipation"];
    auto paper = [](const nlohmann::json& w) {
      return w.is_null() ? std::string("-") : fmt::format("{:.3f}", w["epsilon_paper_reading"].get<double>());
    };
    tab << fmt::format("{:<16} {:>11}{:>11} {:>11}{:>11} {:>11}{:>11}\n", j["id"].get<std::string>(),
                       eps_of(d["per_interval"]["before_tau_c"]), eps_of(d["per_interval"]["after_tau_c"]),
                       paper(d["per_interval"]["before_tau_c"]), paper(d["per_interval"]["after_tau_c"]),
                       eps_of(d["per_collision"]["before_tau_c"]), eps_of(d["per_collision"]["after_tau_c"]));
  }

}

void collapses_across_q_and_delta(const std::vector<Replica>& reps, nlohmann::json& out) {
  // Across Q (same slip and delta) and across delta (same slip, Q = 1).
  std::map<std::pair<int, double>, std::vector<const Replica*>> by_slip_delta;
  std::map<int, std::vector<const Replica*>> by_slip;
  for (const auto& r : reps) {
    if (r.usable) by_slip_delta[{r.slip, r.delta}].push_back(&r);
    if (r.usable && r.Q == 1.0) by_slip[r.slip].push_back(&r);       // a spread needs no fit
  }
  for (const auto& [key, g] : by_slip_delta)
    if (g.size() >= 2) {
      // Eq. 2 needs each curve's tau_c: without a fit of every curve, the raw curves only (Figs. 6-7).
      const bool all_fitted = std::all_of(g.begin(), g.end(), [](const Replica* r) { return r->fitted; });
      nlohmann::json j;
      if (all_fitted) {
        double alpha = 0;
        std::vector<Eq1Params> models;
        std::vector<double> tcs, se_tcs;
        for (const auto* r : g) {
          alpha += alpha_of_psi1(r->fit.value.psi1) / double(g.size());
          models.push_back(r->fit.value);
          tcs.push_back(r->fit.value.tau_c);
          se_tcs.push_back(r->fit.se.tau_c);
        }
        j = collapse_json(g, alpha, models, 4.0, why_tau_c_undetermined(true, tcs, se_tcs));
      } else {
        // Not every curve has a fit of its own: a joint fit of the group (psi1, psi2 shared,
        // A and tau_c per Q) gives each curve its tau_c, as the joint fit over slips does.
        std::vector<Curve> curves;
        for (const auto* r : g) curves.push_back(r->curve);
        const JointFit jq = fit_eq1_joint(curves);
        std::vector<Eq1Params> models;
        std::vector<double> qs;
        for (std::size_t k = 0; k < g.size(); ++k) {
          models.push_back({jq.A[k], jq.psi1, jq.psi2, jq.tau_c[k]});
          qs.push_back(g[k]->Q);
        }
        j = collapse_json(g, alpha_of_psi1(jq.psi1), models, 2.0 + 2.0 / double(g.size()),
                          why_tau_c_undetermined(jq.converged, jq.tau_c, jq.se_tau_c));
        j["joint"] = {{"Q", qs}, {"psi1", jq.psi1}, {"se_psi1", jq.se_psi1}, {"psi2", jq.psi2}, {"se_psi2", jq.se_psi2},
                      {"A", jq.A}, {"se_A", jq.se_A}, {"tau_c", jq.tau_c}, {"se_tau_c", jq.se_tau_c},
                      {"converged", jq.converged}, {"rms_log", jq.rms_log}};
      }
      j["slip"] = key.first;
      j["delta"] = key.second;
      out["collapse"]["across_Q"].push_back(j);
    }
  for (const auto& [slip, g] : by_slip)
    if (g.size() >= 2) {
      // Replicas after one slip at different delta: spread in tau = t - t_s against t - t_c.
      std::vector<std::vector<double>> x_s, x_c, y;
      for (const auto* r : g) {
        x_s.push_back(r->curve.tau);
        x_c.emplace_back();
        for (double t : r->curve.tau) x_c.back().push_back(t - r->delta);
        y.push_back(r->curve.K);
      }
      nlohmann::json j = {{"slip", slip}, {"n_curves", g.size()}};
      try {
        j["spread_in_t_minus_t_s"] = spread(x_s, y);
        j["spread_in_t_minus_t_c"] = spread(x_c, y);
      } catch (const std::exception& e) {
        j["error"] = e.what();
      }
      out["collapse"]["across_delta"].push_back(j);
    }
}

// Eq. 2 without fits (collapse.hpp fit_free_collapse) over one group of
// replicas: rescaled by tau_x and, separately, by tau_b; alpha from the
// group's mean early exponent (psi on the early window); each curve's own
// power law as its noise model (p = 2).
nlohmann::json fit_free_json(const std::vector<const Replica*>& g) {
  nlohmann::json j;
  std::vector<std::string> ids;
  for (const auto* r : g) ids.push_back(r->id);
  j["replicas"] = ids;
  // alpha from the mean early exponent of the replicas that cover the early window
  double psi1 = 0;
  int n_early = 0;
  for (const auto* r : g)
    if (std::isfinite(r->crossover.psi_early_window)) { psi1 += r->crossover.psi_early_window; ++n_early; }
  psi1 = n_early > 0 ? psi1 / n_early : NAN;
  j["psi_early_mean"] = std::isfinite(psi1) ? nlohmann::json(psi1) : nlohmann::json(nullptr);
  j["n_psi_early"] = n_early;
  for (const auto& [key, member] : {std::pair{"tau_x", &Replica::crossover}, std::pair{"tau_b", &Replica::backbone_x}}) {
    // A curve joins only with a measured time scale: one without a crossing,
    // or whose psi is past midway already at the first centre (tau_x only an
    // upper bound), has none, and is left out and named.
    std::vector<Curve> curves;
    std::vector<Eq1Params> models;
    std::vector<double> scale;
    nlohmann::json e, kept = nlohmann::json::array(), left_out = nlohmann::json::array();
    for (const auto* r : g) {
      const Crossover& c = r->*member;
      if (!std::isfinite(c.tau_x) || c.tau_x_upper_bound) {
        left_out.push_back({{"id", r->id}, {"why", c.tau_x_upper_bound ? "psi past midway at the first centre: "
                                                                          "its crossover only an upper bound"
                                                                        : "no crossover"}});
        continue;
      }
      kept.push_back(r->id);
      curves.push_back(r->curve);
      models.push_back({r->power.B, r->power.psi, r->power.psi, INFINITY});
      scale.push_back(c.tau_x);
    }
    e["replicas"] = kept;
    e["left_out"] = left_out;
    e["scale"] = scale;
    try {
      if (!std::isfinite(psi1)) throw std::invalid_argument("no replica covers the early window");
      if (curves.size() < 2)
        throw std::invalid_argument(fmt::format("fewer than two curves with a measured time scale ({} left out)",
                                                left_out.size()));
      const double alpha = alpha_of_psi1(psi1);
      const FitFreeCollapse f = fit_free_collapse(curves, scale, alpha, models, 2.0);
      e.update({{"alpha", alpha}, {"raw_spread", f.collapse.raw_spread}, {"rescaled_spread", f.collapse.rescaled_spread},
                {"quality", f.collapse.quality}, {"noise_bound", f.noise.bound}, {"noise_points", f.noise.n_points},
                {"verdict", f.verdict}, {"p_shuffled", f.p_shuffled}, {"shuffled_pass_share", f.shuffled_pass_share},
                {"n_shuffled", f.n_shuffled}, {"verdict_with_control", f.verdict_with_control}});
    } catch (const std::exception& ex) {
      e["error"] = std::string("not computed: ") + ex.what();
    }
    j[key] = e;
  }
  return j;
}

void fit_free_collapses(const std::vector<Replica>& reps, nlohmann::json& out) {
  std::map<std::pair<int, double>, std::vector<const Replica*>> by_slip_delta;
  std::map<double, std::vector<const Replica*>> q1_by_delta;
  for (const auto& r : reps) {
    if (!r.usable) continue;
    by_slip_delta[{r.slip, r.delta}].push_back(&r);
    if (r.Q == 1.0) q1_by_delta[r.delta].push_back(&r);
  }
  for (const auto& [delta, g] : q1_by_delta)
    if (g.size() >= 2) {
      nlohmann::json j = fit_free_json(g);
      j["delta"] = delta;
      out["collapse_fit_free"]["across_slips"].push_back(j);
    }
  for (const auto& [key, g] : by_slip_delta)
    if (g.size() >= 2 && std::any_of(g.begin(), g.end(), [](const Replica* r) { return r->Q != 1.0; })) {
      nlohmann::json j = fit_free_json(g);
      j["slip"] = key.first;
      j["delta"] = key.second;
      out["collapse_fit_free"]["across_Q"].push_back(j);
    }
}

nlohmann::json analyze(const std::string& dir, const AnalyzeOptions& opt, std::string* table) {
  const fs::path root(dir);
  std::ifstream in(root / "manifest.json");
  if (!in) throw InputError(dir + ": no manifest.json (not a granref campaign folder)");
  nlohmann::json manifest;
  in >> manifest;
  const std::vector<Replica> reps = load_replicas(root, manifest, opt);
  nlohmann::json out;
  out["folder"] = dir;
  out["options"] = {{"tau_min", opt.tau_min}, {"tau_min_factor", opt.tau_min_factor},
                    {"quiet_factor", opt.quiet_factor}, {"exclude_slipping", opt.exclude_slipping},
                    {"from_last_slip", opt.from_last_slip}};
  if (opt.with_rotation) out["options"]["with_rotation"] = true;  // written only when set: older summaries stay as they were
  std::ostringstream tab;
  const std::vector<const Replica*> q1 = replica_records(reps, opt, out, tab);
  running_exponent_record(q1, opt, out, tab);
  joint_fit_and_slip_collapse(q1, out, tab);
  loss_scaling_table(out, tab);
  collapses_across_q_and_delta(reps, out);
  fit_free_collapses(reps, out);
  tab << against_the_paper(reps, out);
  if (table) *table = tab.str();
  return out;
}

}  // namespace

}  // namespace granref::analysis
