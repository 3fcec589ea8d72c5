#pragma once
// The data collapse of Eq. 2: K(tau) = tau_c^-alpha G(tau / tau_c), with
// G(x) = x^-psi1 (x + 1)^(psi1 - psi2) and alpha = psi1 + psi1/(1 + psi1)
// (paper; 1.865 for psi1 = 1.3).
//
// Collapse quality: the spread of a set of curves is the mean, over a grid
// of 64 points evenly spaced in ln x across the range all curves cover, of
// the variance across curves of ln y (each curve interpolated linearly in
// ln x - ln y). The quality of a rescaling is the spread of the rescaled
// curves (x = tau/tau_c, y = tau_c^alpha K) divided by the spread of the raw
// ones (x = tau, y = K): 0 for a perfect collapse, ~1 for no improvement.
#include <string>
#include <vector>

#include "granref/analysis/fits.hpp"

namespace granref::analysis {

double alpha_of_psi1(double psi1);

// Mean variance of ln y across curves over their common range of ln x.
// Throws if the curves share no range of x.
double spread(const std::vector<std::vector<double>>& x, const std::vector<std::vector<double>>& y);

// The spread of the curves as they are, (tau, K).
double raw_spread(const std::vector<Curve>& curves);

struct Collapse {
  double raw_spread = 0.0;       // curves in (tau, K)
  double rescaled_spread = 0.0;  // curves in (tau/tau_c, tau_c^alpha K)
  double quality = 0.0;          // rescaled / raw
};
Collapse collapse_quality(const std::vector<Curve>& curves, const std::vector<double>& tau_c, double alpha);

// The spread replica noise alone would give. If each curve k were its smooth
// law m_k (an Eq. 1 curve) plus independent noise of variance s_k^2, the
// variance across curves at one point would have expectation mean_k s_k^2,
// whatever the s_k (the sample variance of independent values with unequal
// variances). The spread averages it over the grid, so
//   floor = mean_k s_k^2,  s_k^2 = sum_i (ln K_i - ln m_k(tau_i))^2 / (n_k - p)
// with p the parameters fitted per curve. Interpolating between bins only
// lowers the noise (by up to 2/3 for independent bins), so the floor is an
// upper estimate. The spread's own scatter: n_points independent bins of the
// sparsest curve in the common range, each a sample variance of m curves
// (relative sd sqrt(2/(m - 1)) for Gaussian noise), give relative sd
// sqrt(2 / ((m - 1) n_points)); bound = floor (1 + 3 sd), a one-sided 3-sigma
// upper limit of what noise produces.
struct NoiseFloor {
  double floor = 0.0, bound = 0.0;
  int n_points = 0;  // bins of the sparsest curve inside the common range
};
NoiseFloor noise_floor(const std::vector<Curve>& curves, const std::vector<Eq1Params>& models, double params_per_curve,
                       const std::vector<double>& tau_c, double alpha);

// What a set of curves shows (docs/analysis.md "The collapse test"):
// "collapse": the rescaled spread is within the noise bound and the raw one
// is not; "raw curves agree within noise": nothing to collapse; "no collapse":
// the rescaled spread exceeds the noise bound.
std::string collapse_verdict(const Collapse& c, const NoiseFloor& n);

// Eq. 2's rescaling is set by the data only where every curve's tau_c is: a
// fit that did not converge, or a tau_c whose standard error exceeds it (a
// crossover beyond the data, where Eq. 1 is one power law whatever tau_c),
// leaves the rescaled curves arbitrary, so no verdict on Eq. 2 can be drawn.
// Returns why, or "" when every tau_c is determined.
std::string why_tau_c_undetermined(bool converged, const std::vector<double>& tau_c,
                                   const std::vector<double>& se_tau_c);

// The verdict where tau_c is not determined: the raw curves only, against the
// noise bound of a model without a crossover (docs/analysis.md).
//   "tau_c not determined: raw curves agree within noise" | "... differ beyond noise"
std::string raw_verdict(double raw_spread, const NoiseFloor& n);

// Eq. 2 without fits: each curve rescaled by a time it gives fit-free (tau_x
// or tau_b, running_exponent.hpp) and alpha from the measured early exponent,
// judged against the noise bound of `models` (each curve's own power law:
// no crossover assumed) and against a control: the same rescaling with the
// times shuffled among the curves (every permutation but the identity for up
// to 7 curves, else 5000 drawn with a fixed seed). p_shuffled is the share of
// shuffled assignments whose rescaled spread is at most the true one; a
// collapse that the shuffled times give as well (p_shuffled >= 0.05) is no
// verdict on Eq. 2.
struct FitFreeCollapse {
  Collapse collapse;
  NoiseFloor noise;
  std::string verdict;            // collapse_verdict's
  double p_shuffled = 1.0;        // share of shuffled assignments at least as good
  double shuffled_pass_share = 0; // share of shuffled assignments within the noise bound
  int n_shuffled = 0;
  std::string verdict_with_control;  // verdict, or "no verdict: ..." when the control passes as well
};
FitFreeCollapse fit_free_collapse(const std::vector<Curve>& curves, const std::vector<double>& tau_scale, double alpha,
                                  const std::vector<Eq1Params>& models, double params_per_curve);

// alpha minimising the rescaled spread (GSL Brent minimiser on [lo, hi]).
double fit_alpha(const std::vector<Curve>& curves, const std::vector<double>& tau_c, double lo = 0.0,
                 double hi = 5.0);

}  // namespace granref::analysis
