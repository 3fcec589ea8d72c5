#include "granref/analysis/running_exponent.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "granref/analysis/fits.hpp"

namespace granref::analysis {

std::vector<double> bin_centres(double lo, double hi, int per_decade) {
  if (per_decade < 1) throw std::invalid_argument("bin_centres: per_decade must be >= 1");
  std::vector<double> out;
  if (!(lo > 0) || !(hi >= lo)) return out;
  const int b0 = int(std::floor(per_decade * std::log10(lo))) - 1, b1 = int(std::ceil(per_decade * std::log10(hi))) + 1;
  for (int b = b0; b <= b1; ++b) {
    const double c = std::pow(10.0, (b + 0.5) / per_decade);
    if (c >= lo && c <= hi) out.push_back(c);
  }
  return out;
}

RunningExponent running_exponent(const std::vector<double>& tau, const std::vector<double>& K,
                                 const std::vector<double>& centres, double width_decades) {
  if (tau.size() != K.size()) throw std::invalid_argument("running_exponent: tau and K differ in length");
  if (!(width_decades > 0)) throw std::invalid_argument("running_exponent: the window must be > 0 decades wide");
  RunningExponent r;
  const double half = 0.5 * width_decades * std::log(10.0);  // in ln tau
  for (double c : centres) {
    const double lc = std::log(c);
    std::vector<double> x, y;
    int below = 0, above = 0;
    for (std::size_t i = 0; i < tau.size(); ++i) {
      if (!(tau[i] > 0 && K[i] > 0)) continue;
      const double xi = std::log(tau[i]) - lc;
      if (!(std::abs(xi) < half)) continue;  // open: a bin whose mean tau sits on the edge is out
      x.push_back(xi);
      y.push_back(std::log(K[i]));
      (xi < 0 ? below : above) += 1;
    }
    if (below < 2 || above < 2) continue;
    const LineFit f = fit_line(x, y);
    r.tau.push_back(c);
    r.psi.push_back(-f.c1);
    r.se.push_back(f.se_c1);
    r.n.push_back(f.n);
  }
  return r;
}

RunningExponent mean_running_exponent(const std::vector<RunningExponent>& replicas, int min_replicas) {
  std::vector<double> all;
  for (const auto& r : replicas) all.insert(all.end(), r.tau.begin(), r.tau.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());  // centres from bin_centres: equal bit for bit
  RunningExponent m;
  for (double c : all) {
    std::vector<double> v;
    for (const auto& r : replicas) {
      const auto it = std::find(r.tau.begin(), r.tau.end(), c);
      if (it != r.tau.end()) v.push_back(r.psi[std::size_t(it - r.tau.begin())]);
    }
    if (int(v.size()) < std::max(1, min_replicas)) continue;
    double mean = 0;
    for (double x : v) mean += x / double(v.size());
    double ss = 0;
    for (double x : v) ss += (x - mean) * (x - mean);
    m.tau.push_back(c);
    m.psi.push_back(mean);
    m.se.push_back(v.size() > 1 ? std::sqrt(ss / double(v.size() - 1) / double(v.size())) : NAN);
    m.n.push_back(int(v.size()));
  }
  return m;
}

double crossover_time(const RunningExponent& r, double psi_early, double psi_late, double tau_from,
                      bool* at_first_centre) {
  if (at_first_centre) *at_first_centre = false;
  // Equal up to round-off: no crossover to look for (a spurious one would be found in the noise of the last digit).
  if (!(std::abs(psi_late - psi_early) > 1e-9 * std::max(1.0, std::abs(psi_early)))) return NAN;
  const double mid = 0.5 * (psi_early + psi_late), sign = psi_late > psi_early ? 1.0 : -1.0;
  for (std::size_t i = 0; i < r.tau.size(); ++i) {
    if (r.tau[i] < tau_from) continue;
    if (sign * (r.psi[i] - mid) < 0) continue;
    // the first centre at or past the midpoint: interpolate from the one before
    if (i == 0 || r.tau[i - 1] < tau_from) {
      if (at_first_centre) *at_first_centre = true;
      return r.tau[i];
    }
    const double a = r.psi[i - 1], b = r.psi[i];
    const double f = (mid - a) / (b - a);
    return std::exp(std::log(r.tau[i - 1]) + f * (std::log(r.tau[i]) - std::log(r.tau[i - 1])));
  }
  return NAN;
}

namespace {
std::vector<double> window_centres(const std::vector<double>& tau, const CrossoverWindows& w) {
  if (tau.empty()) return {};
  return bin_centres(*std::min_element(tau.begin(), tau.end()), *std::max_element(tau.begin(), tau.end()),
                     w.per_decade);
}
}  // namespace

Crossover crossover_of_curve(const std::vector<double>& tau, const std::vector<double>& K, const CrossoverWindows& w) {
  Crossover c;
  c.curve = running_exponent(tau, K, window_centres(tau, w), w.width_decades);
  // Both windows covered to within one bin at each end (a curve that stops
  // inside the late window would give its exponent over part of it only; a
  // replica's first bin past tau = 20 has its mean tau near 22).
  const double slack = std::pow(10.0, 1.0 / w.per_decade);
  const bool any = !tau.empty();
  const double tau_lo = any ? *std::min_element(tau.begin(), tau.end()) : 0.0;
  const double tau_hi = any ? *std::max_element(tau.begin(), tau.end()) : 0.0;
  const bool covers_early = any && tau_lo <= w.early_lo * slack && tau_hi >= w.early_hi / slack;
  const bool covers = covers_early && tau_hi >= w.late_hi / slack;
  // The early window's fit, whether or not the late window is covered.
  std::optional<PowerLawFit> early;
  if (covers_early) {
    try {
      early = fit_power_law(tau, K, w.early_lo, w.early_hi);
      c.psi_early_window = early->psi; c.se_psi_early_window = early->se_psi;
    } catch (const std::invalid_argument&) {}  // too few bins in it: stays NaN
  }
  try {
    if (!covers || !early) throw std::invalid_argument("windows not covered");
    const PowerLawFit l = fit_power_law(tau, K, w.late_lo, w.late_hi);
    c.psi_early = early->psi; c.se_psi_early = early->se_psi;
    c.psi_late = l.psi; c.se_psi_late = l.se_psi;
  } catch (const std::invalid_argument&) {
    c.tau_x = NAN;
    c.se_ln_tau_x = NAN;
    c.covers_windows = false;
    c.why_not = "the curve does not cover both the early and the late window";
    return c;
  }
  c.tau_x = crossover_time(c.curve, c.psi_early, c.psi_late, w.early_lo, &c.tau_x_upper_bound);
  c.se_ln_tau_x = NAN;
  if (!std::isfinite(c.tau_x)) c.why_not = "psi(tau) does not cross midway between its early and late values";
  return c;
}

Crossover crossover_over_replicas(const std::vector<CurvePoints>& replicas, const CrossoverWindows& w) {
  Crossover c;
  c.tau_x = c.se_ln_tau_x = NAN;
  const std::size_t m = replicas.size();
  std::vector<RunningExponent> curves;
  std::vector<double> early, late;
  for (const auto& r : replicas) {
    const Crossover one = crossover_of_curve(r.tau, r.K, w);
    if (!one.covers_windows) {
      c.covers_windows = false;
      c.why_not = "a replica does not cover both the early and the late window";
      return c;
    }
    curves.push_back(one.curve);
    early.push_back(one.psi_early);
    late.push_back(one.psi_late);
  }
  if (m == 0) {
    c.why_not = "no replica";
    return c;
  }
  auto mean_of = [](const std::vector<double>& v, std::size_t skip) {
    double s = 0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < v.size(); ++k)
      if (k != skip) { s += v[k]; ++n; }
    return s / double(n);
  };
  auto sem_of = [&](const std::vector<double>& v) {
    if (v.size() < 2) return double(NAN);
    const double mu = mean_of(v, v.size());
    double ss = 0;
    for (double x : v) ss += (x - mu) * (x - mu);
    return std::sqrt(ss / double(v.size() - 1) / double(v.size()));
  };
  const int need = m >= 2 ? 2 : 1;
  c.curve = mean_running_exponent(curves, need);
  c.psi_early = mean_of(early, m); c.se_psi_early = sem_of(early);
  c.psi_late = mean_of(late, m); c.se_psi_late = sem_of(late);
  c.tau_x = crossover_time(c.curve, c.psi_early, c.psi_late, w.early_lo, &c.tau_x_upper_bound);
  if (!std::isfinite(c.tau_x)) {
    c.why_not = "the mean psi(tau) does not cross midway between its early and late values";
    return c;
  }
  // Its error by the delta method: psi(tau_x) = psi_mid, so a shift d of the
  // curve or of the midpoint moves ln tau_x by d / (d psi / d ln tau); the
  // slope from a line through the mean curve's centres within half a window
  // of tau_x, the errors of psi there (interpolated) and of psi_mid from the
  // replicas' spread.
  if (m < 2) return c;
  const double half = 0.5 * w.width_decades * std::log(10.0), lx = std::log(c.tau_x);
  std::vector<double> x, y;
  double se_at = NAN;
  for (std::size_t i = 0; i < c.curve.tau.size(); ++i) {
    const double li = std::log(c.curve.tau[i]);
    if (std::abs(li - lx) < half) { x.push_back(li); y.push_back(c.curve.psi[i]); }
    if (i > 0 && c.curve.tau[i - 1] <= c.tau_x && c.curve.tau[i] >= c.tau_x) {
      const double f = (lx - std::log(c.curve.tau[i - 1])) / (li - std::log(c.curve.tau[i - 1]));
      se_at = c.curve.se[i - 1] + f * (c.curve.se[i] - c.curve.se[i - 1]);
    }
  }
  if (x.size() < 3 || !std::isfinite(se_at)) return c;
  const double slope = fit_line(x, y).c1;
  const double sign = c.psi_late > c.psi_early ? 1.0 : -1.0;
  if (!(sign * slope > 0)) return c;  // psi does not run toward the late value there: no error to give
  const double se_mid = 0.5 * std::sqrt(c.se_psi_early * c.se_psi_early + c.se_psi_late * c.se_psi_late);
  c.se_ln_tau_x = std::sqrt(se_at * se_at + se_mid * se_mid) / std::abs(slope);
  return c;
}

EarlyRegimeVerdict early_regime(const Crossover& c, const EarlyRegimeCriterion& k) {
  EarlyRegimeVerdict v;
  const RunningExponent& r = c.curve;
  std::size_t run_start = 0;
  bool in_run = false;
  for (std::size_t i = 0; i <= r.tau.size(); ++i) {
    const bool in_band = i < r.tau.size() && r.tau[i] <= k.tau_before && std::abs(r.psi[i] - k.target) <= k.tol;
    if (in_band && !in_run) { run_start = i; in_run = true; }
    if (!in_band && in_run) {
      const double span = std::log10(r.tau[i - 1] / r.tau[run_start]);
      if (span > v.plateau_decades || v.plateau_to == 0) {
        v.plateau_decades = span;
        v.plateau_from = r.tau[run_start];
        v.plateau_to = r.tau[i - 1];
      }
      in_run = false;
    }
  }
  v.plateau = v.plateau_decades >= k.min_decades;
  v.crossover_in_range = std::isfinite(c.tau_x) && c.tau_x >= k.tau_x_lo && c.tau_x <= k.tau_x_hi;
  v.psi_max_after_tau_x = NAN;
  if (std::isfinite(c.tau_x)) {
    for (std::size_t i = 0; i < r.tau.size(); ++i)
      if (r.tau[i] > c.tau_x)
        v.psi_max_after_tau_x = std::isfinite(v.psi_max_after_tau_x) ? std::max(v.psi_max_after_tau_x, r.psi[i]) : r.psi[i];
  }
  v.rises = std::isfinite(v.psi_max_after_tau_x) && v.psi_max_after_tau_x > k.psi_past;
  v.meets = v.plateau && v.crossover_in_range && v.rises;
  return v;
}

}  // namespace granref::analysis
