// The running exponent psi(tau) = -d ln K / d ln tau and the crossover time
// tau_x it gives without an Eq. 1 fit: exact on exact power laws, within the
// derived window bound on exact Eq. 1 curves, an error bar from the replicas'
// spread that covers the truth at its nominal rate, and the early-regime
// criterion that tells the paper's curve from today's.
#include <catch2/catch.hpp>

#include <cmath>

#include <gsl/gsl_cdf.h>

#include "granref/analysis/fits.hpp"
#include "granref/analysis/running_exponent.hpp"
#include "granref/core/random.hpp"

using namespace granref;
using namespace granref::analysis;

namespace {
// Exact log-spaced points, per_decade per decade, over [lo, hi].
CurvePoints eq1_points(const Eq1Params& p, double lo, double hi, int per_decade = 10, double sigma = 0.0,
                       std::uint64_t seed = 1) {
  CurvePoints c;
  Rng rng(seed, 7);
  // at the middles of the log bins (log_bins.hpp), as a replica's bins are
  const int b0 = int(std::ceil(per_decade * std::log10(lo) - 0.5)), b1 = int(std::floor(per_decade * std::log10(hi) - 0.5));
  for (int b = b0; b <= b1; ++b) {
    const double tau = std::pow(10.0, (b + 0.5) / per_decade);
    c.tau.push_back(tau);
    c.K.push_back(eq1(p, tau) * std::exp(sigma * rng.normal()));
  }
  return c;
}
// psi of Eq. 1 at tau, and its second derivative in ln tau.
double psi_exact(const Eq1Params& p, double tau) {
  const double s = tau / p.tau_c;
  return p.psi1 + (p.psi2 - p.psi1) * s / (1 + s);
}
// the bins' middles: every window then holds 5 points symmetric in ln tau
std::vector<double> grid_centres(double lo, double hi) { return bin_centres(lo, hi, 10); }
}  // namespace

TEST_CASE("the running exponent is exact on a power law and within its window bound on Eq. 1", "[analysis]") {
  const Eq1Params power{2.0, 1.7, 1.7, 1e3};
  const CurvePoints pl = eq1_points(power, 1, 1e5);
  const RunningExponent r = running_exponent(pl.tau, pl.K, grid_centres(1, 1e5), 0.5);
  REQUIRE(r.tau.size() > 30);
  for (std::size_t i = 0; i < r.tau.size(); ++i) CHECK(r.psi[i] == Approx(1.7).margin(1e-12));  // round-off only

  const Eq1Params p{1.0, 1.3, 1.8, 7000};
  const CurvePoints c = eq1_points(p, 1, 1e6);
  const RunningExponent e = running_exponent(c.tau, c.K, grid_centres(1, 1e6), 0.5);
  // Window of 5 points at x = k h, k = -2..2, h = 0.1 ln 10 (symmetric):
  // <x^4>/<x^2> = h^2 (2*16 + 2*1)/(2*4 + 2*1) = 3.4 h^2. Bound (header):
  // |psi2 - psi1| 0.0962 <x^4> / (6 <x^2>).
  const double h = 0.1 * std::log(10.0);
  const double bound = std::abs(p.psi2 - p.psi1) * 0.0962 * 3.4 * h * h / 6.0;
  REQUIRE(e.tau.size() > 40);
  double worst = 0;
  for (std::size_t i = 0; i < e.tau.size(); ++i) {
    worst = std::max(worst, std::abs(e.psi[i] - psi_exact(p, e.tau[i])));
    CHECK(std::abs(e.psi[i] - psi_exact(p, e.tau[i])) <= bound);
  }
  CHECK(worst > 0.1 * bound);  // the bound is of the right size, not vacuous
}

TEST_CASE("a window without two points on each side of its centre gives no estimate", "[analysis]") {
  const CurvePoints c = eq1_points({1, 1.5, 1.5, 1}, 10, 1000);
  const RunningExponent r = running_exponent(c.tau, c.K, {c.tau[0], c.tau[1], c.tau[2], c.tau[10], c.tau.back()}, 0.5);
  REQUIRE(r.tau.size() == 2);  // tau[0], tau[1] and the last have fewer than 2 points on one side
  CHECK(r.tau[0] == c.tau[2]);
  CHECK(r.tau[1] == c.tau[10]);
  CHECK(r.n[1] == 5);  // bins b - 2 .. b + 2: half a decade at 10 per decade
  CHECK(r.psi[1] == Approx(1.5).margin(1e-12));
}

TEST_CASE("the crossover time of exact Eq. 1 is where psi crosses midway", "[analysis]") {
  const Eq1Params p{1.0, 1.3, 1.8, 7000};
  const CurvePoints c = eq1_points(p, 10, 1e5);
  const CrossoverWindows w;
  const Crossover x = crossover_of_curve(c.tau, c.K, w);
  REQUIRE(x.why_not.empty());
  // psi(tau_x) = (psi_early + psi_late)/2 on the exact curve: invert psi_exact.
  const double mid = 0.5 * (x.psi_early + x.psi_late);
  const double s = (mid - p.psi1) / (p.psi2 - mid);
  const double expected = s * p.tau_c;
  // The estimate is within the window bound b of the exact psi, and linear
  // interpolation between centres h = 0.1 ln 10 apart adds at most
  // h^2/8 max|psi''| = h^2/8 0.0962 |psi2 - psi1|; divided by psi's slope in
  // ln tau at tau_x, (psi2 - psi1) s / (1 + s)^2, that bounds the error of ln tau_x.
  const double h = 0.1 * std::log(10.0), dpsi = p.psi2 - p.psi1;
  const double b = dpsi * 0.0962 * 3.4 * h * h / 6.0;
  const double tol_ln = (b + h * h / 8 * 0.0962 * dpsi) / (dpsi * s / ((1 + s) * (1 + s)));
  CHECK(std::abs(std::log(x.tau_x / expected)) <= tol_ln);
  CHECK(x.psi_early == Approx(psi_exact(p, std::sqrt(20.0 * 300.0))).epsilon(0.01));
  CHECK(std::isnan(x.se_ln_tau_x));  // one curve: no replicas to take an error from

  const Crossover none = crossover_of_curve(c.tau, c.K, CrossoverWindows{20, 300, 3e5, 3e6});
  CHECK(!none.covers_windows);
  CHECK(std::isnan(none.psi_early));  // not measured: NaN (null in analysis.json), never a number
  CHECK(std::isnan(none.psi_late));
  const CurvePoints short_curve = eq1_points(p, 10, 1e4);  // ends inside the late window [3000, 3e4]
  CHECK(!crossover_of_curve(short_curve.tau, short_curve.K, w).covers_windows);
  const CurvePoints flat = eq1_points({1, 1.8, 1.8, 1}, 10, 1e5);
  CHECK(std::isnan(crossover_of_curve(flat.tau, flat.K, w).tau_x));  // psi_early == psi_late
}

TEST_CASE("a curve already past midway at its first centre gives an upper bound, flagged, not a crossing",
          "[analysis]") {
  // psi rises from 1.5 to 2.0; the first centre from tau_from = 20 on is 22.4
  RunningExponent r;
  r.tau = {17.8, 22.4, 28.2, 35.5, 44.7};
  r.se = {0, 0, 0, 0, 0};
  r.n = {5, 5, 5, 5, 5};
  bool at_first = true;
  r.psi = {1.5, 1.6, 1.7, 1.8, 1.9};  // midway 1.75 crossed between 28.2 and 35.5
  const double crossed = crossover_time(r, 1.5, 2.0, 20.0, &at_first);
  CHECK_FALSE(at_first);
  CHECK(crossed > 28.2);
  CHECK(crossed < 35.5);
  r.psi = {1.5, 1.9, 1.95, 2.0, 2.0};  // past midway at 22.4 already: no crossing seen
  CHECK(crossover_time(r, 1.5, 2.0, 20.0, &at_first) == 22.4);
  CHECK(at_first);
  // The same on whole curves, psi piecewise constant. Slower first (1.0), then
  // 1.8: the first centres lie below midway, the crossing is a true one. Then a
  // hump (1.0, 2.6, 2.0): the early window's mean (~2.2) is above the late 2.0,
  // so psi must fall to cross midway, and the first centre's 1.0 is past it.
  CurvePoints c;
  double lnK = 0;
  for (double b = 10; b <= 50; ++b) {
    const double tau = std::pow(10.0, (b + 0.5) / 10), prev = std::pow(10.0, (b - 0.5) / 10);
    const double psi = tau < 40 ? 1.0 : 1.8;
    lnK -= psi * std::log(tau / prev);
    c.tau.push_back(tau);
    c.K.push_back(std::exp(lnK));
  }
  const Crossover x = crossover_of_curve(c.tau, c.K, CrossoverWindows{});
  REQUIRE(x.why_not.empty());
  CHECK_FALSE(x.tau_x_upper_bound);  // 1.0 at the first centres, below midway: a true crossing later
  lnK = 0;
  c = {};
  for (double b = 10; b <= 50; ++b) {
    const double tau = std::pow(10.0, (b + 0.5) / 10), prev = std::pow(10.0, (b - 0.5) / 10);
    const double psi = tau < 40 ? 1.0 : (tau < 300 ? 2.6 : 2.0);
    lnK -= psi * std::log(tau / prev);
    c.tau.push_back(tau);
    c.K.push_back(std::exp(lnK));
  }
  const Crossover y = crossover_of_curve(c.tau, c.K, CrossoverWindows{});
  REQUIRE(y.why_not.empty());
  CHECK(y.psi_late < y.psi_early);
  CHECK(y.tau_x_upper_bound);  // psi = 1.0 at the first centre is past midway toward the lower late value
  CHECK(y.tau_x == Approx(std::pow(10.0, 13.5 / 10)));
}

TEST_CASE("the backbone's crossover, faster to slower decay, is found as the reverse is, in the backbone windows",
          "[analysis]") {
  // The backbone windows of granref analyze (campaign_analysis.hpp): the
  // faster regime on [1e3, 3e3], the slower on [1e4, 3e4]. Eq. 1 from psi
  // 3.0 to 1.2 (the paper's backbone: faster, then slower, at tau_c = 7000)
  // and the reverse; the tolerance as in the test above, with |psi2 - psi1|.
  const CrossoverWindows w{1000, 3000, 1e4, 3e4};
  for (const Eq1Params p : {Eq1Params{1.0, 3.0, 1.2, 7000}, Eq1Params{1.0, 1.2, 3.0, 7000}}) {
    INFO("psi " << p.psi1 << " to " << p.psi2);
    const CurvePoints c = eq1_points(p, 10, 3e4);
    const Crossover x = crossover_of_curve(c.tau, c.K, w);
    REQUIRE(x.why_not.empty());
    const double mid = 0.5 * (x.psi_early + x.psi_late);
    const double s = (mid - p.psi1) / (p.psi2 - mid);
    const double h = 0.1 * std::log(10.0), dpsi = std::abs(p.psi2 - p.psi1);
    const double b = dpsi * 0.0962 * 3.4 * h * h / 6.0;
    const double tol_ln = (b + h * h / 8 * 0.0962 * dpsi) / (dpsi * s / ((1 + s) * (1 + s)));
    CHECK(std::abs(std::log(x.tau_x / (s * p.tau_c))) <= tol_ln);
    CHECK((x.psi_early > x.psi_late) == (p.psi1 > p.psi2));  // the direction is the curve's
  }
  // Over replicas with noise (sigma = 0.05 in ln K per bin, 8 replicas) the
  // faster-to-slower crossover has an error, and the truth within 3 of it.
  const Eq1Params p{1.0, 3.0, 1.2, 7000};
  std::vector<CurvePoints> reps;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) reps.push_back(eq1_points(p, 10, 3e4, 10, 0.05, seed));
  const Crossover m = crossover_over_replicas(reps, w);
  REQUIRE(m.why_not.empty());
  REQUIRE(std::isfinite(m.se_ln_tau_x));
  const double mid = 0.5 * (m.psi_early + m.psi_late);
  const double truth = (mid - p.psi1) / (p.psi2 - mid) * p.tau_c;
  // + 0.05: above the noise-free bias bound of the loop above (0.014 at s = 1)
  CHECK(std::abs(std::log(m.tau_x / truth)) <= 3.0 * m.se_ln_tau_x + 0.05);
}

TEST_CASE("the running exponent's error over replicas covers the truth at its nominal rate", "[analysis]") {
  // n replicas of Eq. 1 with independent noise sigma in ln K per bin. The
  // mean of their slopes is unbiased (the estimator is linear in ln K), so
  // mean +- t_{0.975, n-1} se covers the noise-free slope in 95% of seeds:
  // over 400 seeds, 380 hits with binomial sd 4.4; accept [367, 393] (3 sd).
  const Eq1Params p{1.0, 1.3, 1.8, 3000};
  const int n_rep = 5;
  const double t975 = gsl_cdf_tdist_Pinv(0.975, n_rep - 1);
  const std::vector<double> centres = {100.0 * std::pow(10.0, 0.05), 3000.0 * std::pow(10.0, 0.05)};
  const CurvePoints exact = eq1_points(p, 10, 1e5);
  const RunningExponent truth = running_exponent(exact.tau, exact.K, centres, 0.5);
  REQUIRE(truth.tau.size() == 2);
  int hits[2] = {0, 0};
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    std::vector<RunningExponent> reps;
    for (int k = 0; k < n_rep; ++k) {
      const CurvePoints c = eq1_points(p, 10, 1e5, 10, 0.2, seed * 100 + std::uint64_t(k));
      reps.push_back(running_exponent(c.tau, c.K, centres, 0.5));
    }
    const RunningExponent m = mean_running_exponent(reps);
    REQUIRE(m.tau.size() == 2);
    for (int i = 0; i < 2; ++i) hits[i] += std::abs(m.psi[i] - truth.psi[i]) <= t975 * m.se[i];
  }
  CHECK(hits[0] >= 367);
  CHECK(hits[0] <= 393);
  CHECK(hits[1] >= 367);
  CHECK(hits[1] <= 393);
}

TEST_CASE("tau_x over replicas has an error that covers the noise-free tau_x", "[analysis]") {
  // The delta method is first order: while the mean psi's error at tau_x is
  // small against the change of psi over one window (here noise 0.005 in
  // ln K per bin: an error of ~0.003 against a change of ~0.05), mean +- 1.96
  // se covers the noise-free tau_x in 95% of seeds. Over 400 seeds: 380 hits,
  // binomial sd 4.4; accept [367, 393] (3 sd), so that an error too large
  // fails as well as one too small.
  const Eq1Params p{1.0, 1.3, 1.8, 3000};
  const CrossoverWindows w;
  const CurvePoints exact = eq1_points(p, 10, 1e5);
  const double truth = crossover_of_curve(exact.tau, exact.K, w).tau_x;
  REQUIRE(std::isfinite(truth));
  int hits = 0;
  double se_sum[2] = {0, 0};
  for (std::uint64_t seed = 1; seed <= 400; ++seed)
    for (int level = 0; level < 2; ++level) {
      std::vector<CurvePoints> reps;
      for (int k = 0; k < 6; ++k)
        reps.push_back(eq1_points(p, 10, 1e5, 10, level == 0 ? 0.005 : 0.01, seed * 10 + std::uint64_t(k)));
      const Crossover x = crossover_over_replicas(reps, w);
      REQUIRE(std::isfinite(x.tau_x));
      REQUIRE(std::isfinite(x.se_ln_tau_x));
      se_sum[level] += x.se_ln_tau_x;
      if (level == 0) hits += std::abs(std::log(x.tau_x / truth)) <= 1.96 * x.se_ln_tau_x;
    }
  CHECK(hits >= 367);
  CHECK(hits <= 393);
  CHECK(se_sum[1] == Approx(2 * se_sum[0]).epsilon(0.1));  // first order: the error doubles with the noise
}

TEST_CASE("the early-regime criterion holds for the paper's curve and fails for today's shape", "[analysis]") {
  const CrossoverWindows w;
  // The paper: psi1 = 1.3 to tau_c ~ 7000, psi2 = 1.8.
  const CurvePoints paper = eq1_points({1.0, 1.3, 1.8, 7000}, 20, 3e4);
  const EarlyRegimeVerdict yes = early_regime(crossover_of_curve(paper.tau, paper.K, w));
  CHECK(yes.plateau);
  CHECK(yes.crossover_in_range);
  CHECK(yes.rises);
  CHECK(yes.meets);
  // Today's frictional shape: ~1.5 early, crossing over at a few hundred.
  const CurvePoints today = eq1_points({1.0, 1.5, 1.9, 300}, 20, 3e4);
  const EarlyRegimeVerdict no = early_regime(crossover_of_curve(today.tau, today.K, w));
  CHECK(!no.crossover_in_range);
  CHECK(!no.meets);
  // A plateau at 1.3 that never rises is not the paper's regime either.
  const CurvePoints flat = eq1_points({1.0, 1.3, 1.3, 7000}, 20, 3e4);
  const EarlyRegimeVerdict flat_v = early_regime(crossover_of_curve(flat.tau, flat.K, w));
  CHECK(flat_v.plateau);
  CHECK(!flat_v.meets);
}

TEST_CASE("a curve that stops before the late window still gives its early window's exponent", "[analysis]") {
  const CrossoverWindows w;
  // An exact power law K = tau^-1.3 to tau = 3000: the early window's
  // least-squares exponent is exact (to round-off of the log fit).
  CurvePoints power;
  for (int b = 10; b < 35; ++b) {  // bin middles 10^(b + 0.5)/10, tau = 11 .. 2818
    const double tau = std::pow(10.0, (b + 0.5) / 10);
    power.tau.push_back(tau);
    power.K.push_back(std::pow(tau, -1.3));
  }
  const Crossover x = crossover_of_curve(power.tau, power.K, w);
  CHECK(!x.covers_windows);
  CHECK(std::isnan(x.psi_early));  // the pair of windows is not covered: no psi_early, no tau_x ...
  CHECK(std::isnan(x.tau_x));
  CHECK(x.psi_early_window == Approx(1.3).epsilon(1e-12));  // ... but the early window is
  CHECK(std::abs(x.se_psi_early_window) < 1e-12);
  // Where both are covered the two early exponents are one fit.
  const CurvePoints c = eq1_points({1.0, 1.3, 1.8, 7000}, 10, 1e5);
  const Crossover both = crossover_of_curve(c.tau, c.K, w);
  CHECK(both.psi_early_window == both.psi_early);
  // A curve that starts after tau = 20 (a replica whose plate slipped again) covers neither.
  const CurvePoints late_start = eq1_points({1.0, 1.3, 1.8, 7000}, 100, 3000);
  CHECK(std::isnan(crossover_of_curve(late_start.tau, late_start.K, w).psi_early_window));
}
