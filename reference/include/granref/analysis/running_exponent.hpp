#pragma once
// The running exponent of a relaxation curve and the crossover time it
// gives without any fit of Eq. 1.
//
//   psi(tau) = -d ln K / d ln tau
//
// estimated at each window centre c by least squares of ln K on ln tau over
// the curve's points with |log10(tau / c)| < width / 2 (width in decades;
// 0.5: half a decade, i.e. the bins b - 2 .. b + 2 around a bin's middle at
// 10 bins per decade). For Eq. 1, psi runs from psi1 (tau << tau_c) to psi2
// (tau >> tau_c): psi(tau) = psi1 + (psi2 - psi1) s / (1 + s), s = tau / tau_c.
//
// Accuracy on exact data: with x = ln tau - ln c over a window symmetric in x,
// the least-squares slope of f(x) = ln K is f'(0) + R, |R| <= max|f'''|
// <x^4> / (6 <x^2>) (the quadratic term drops out by symmetry; Taylor's
// remainder bounds the rest). f''' = -psi'' in ln tau, so a pure power law is
// exact and an Eq. 1 curve is within (psi2 - psi1) 0.0962 <x^4> / (6 <x^2>)
// (max over s of |s (1 - s) / (1 + s)^3| = 0.0962), 3e-3 (psi2 - psi1) for
// half a decade.
//
// Errors: one curve's is the regression's (residual variance, n - 2 degrees
// of freedom; bins of one replica are correlated, so it understates the
// scatter). Over replicas (mean_running_exponent) the mean of their psi at
// each centre, and its standard error sd / sqrt(n) from their spread.
//
// The crossover time tau_x: where psi first crosses psi_mid = (psi_early +
// psi_late) / 2 going from the early value to the late one (interpolated
// linearly in ln tau between centres), psi_early and psi_late the power-law
// exponents over an early and a late window of tau. Over replicas its error,
// in ln tau_x, is the delta method's: (the error of psi at tau_x and of
// psi_mid, both from the replicas' spread) / |d psi / d ln tau| at tau_x, the
// slope from a line through the mean curve within half a window of tau_x.
// It is first order: reliable while the error of psi at tau_x is small
// against the change of psi over one window; with noisier curves the first
// crossing can jump to a fluctuation and the error understates it. (A
// jackknife over replicas fails for the same reason: the first crossing jumps
// from one centre to the next, a statistic that is not smooth in the data.)
#include <cmath>
#include <string>
#include <vector>

namespace granref::analysis {

struct RunningExponent {
  std::vector<double> tau;  // window centres with an estimate
  std::vector<double> psi, se;
  std::vector<int> n;       // points in the window (one curve) or replicas (a mean)
};

// Centres 10^((b + 1/2) / per_decade) for every b with the centre in [lo, hi]:
// the geometric middles of the log bins (observe/log_bins.hpp), shared by
// replicas whatever their own bins' mean tau.
std::vector<double> bin_centres(double lo, double hi, int per_decade);

// psi at each centre whose window holds at least 2 points on each side of it
// (so that no estimate is one-sided); tau, K > 0.
RunningExponent running_exponent(const std::vector<double>& tau, const std::vector<double>& K,
                                 const std::vector<double>& centres, double width_decades = 0.5);

// The mean over replicas at each centre that at least min_replicas of them have.
RunningExponent mean_running_exponent(const std::vector<RunningExponent>& replicas, int min_replicas = 2);

// tau_x on a running-exponent curve: NaN if psi never crosses psi_mid after
// tau_from, or if psi_early and psi_late are equal to round-off (1e-9). When
// psi is already at or past psi_mid at the first centre from tau_from, no
// crossing is seen: that centre is returned, an upper bound on tau_x, and
// *at_first_centre (where given) is set.
double crossover_time(const RunningExponent& r, double psi_early, double psi_late, double tau_from = 0.0,
                      bool* at_first_centre = nullptr);

// Windows of tau for the early and late exponents, and of the estimator.
struct CrossoverWindows {
  double early_lo = 20, early_hi = 300, late_lo = 3000, late_hi = 3e4;
  double width_decades = 0.5;
  int per_decade = 10;
};

struct Crossover {
  // NaN (null in analysis.json) where the data do not cover both windows
  double psi_early = NAN, se_psi_early = NAN, psi_late = NAN, se_psi_late = NAN;
  // The early window's exponent wherever the data cover that window, the late
  // one or not (a replica run to tau = 3000 only); equal to psi_early when both are.
  double psi_early_window = NAN, se_psi_early_window = NAN;
  double tau_x = 0;          // NaN: no crossing
  double se_ln_tau_x = 0;    // over replicas, the delta method's (NaN: one replica, or psi not running toward psi_late at tau_x)
  bool tau_x_upper_bound = false;  // psi past midway already at the first centre: tau_x is that centre, an upper bound (no error)
  bool covers_windows = true;  // the data reach into both the early and the late window
  std::string why_not;       // empty when tau_x is defined
  RunningExponent curve;     // the running exponent it was read from
};

// One curve (psi_early, psi_late and their errors: fit_power_law's over the
// windows; no error on tau_x).
Crossover crossover_of_curve(const std::vector<double>& tau, const std::vector<double>& K, const CrossoverWindows& w);

// Several replicas of one condition: the mean running exponent, the mean of
// their early and late exponents (errors from their spread), tau_x on the
// mean curve with its error.
struct CurvePoints {
  std::vector<double> tau, K;
};
Crossover crossover_over_replicas(const std::vector<CurvePoints>& replicas, const CrossoverWindows& w);

// The early-regime criterion on one replica's running exponent: psi within
// [target - tol, target + tol] at consecutive centres spanning at least
// min_decades before tau_before; and, after a crossover with tau_x in
// [tau_x_lo, tau_x_hi], psi rising past psi_past.
struct EarlyRegimeCriterion {
  double target = 1.3, tol = 0.15, min_decades = 0.5, tau_before = 3000;
  double tau_x_lo = 2000, tau_x_hi = 2e4, psi_past = 1.6;
};
struct EarlyRegimeVerdict {
  double plateau_decades = 0;  // the longest run of centres in the band before tau_before, in decades
  double plateau_from = 0, plateau_to = 0;
  double psi_max_after_tau_x = 0;  // NaN without tau_x
  bool plateau = false, crossover_in_range = false, rises = false, meets = false;
};
EarlyRegimeVerdict early_regime(const Crossover& c, const EarlyRegimeCriterion& k = {});

}  // namespace granref::analysis
