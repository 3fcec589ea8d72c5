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
#include <vector>

#include "granref/analysis/fits.hpp"

namespace granref::analysis {

double alpha_of_psi1(double psi1);

// Mean variance of ln y across curves over their common range of ln x.
// Throws if the curves share no range of x.
double spread(const std::vector<std::vector<double>>& x, const std::vector<std::vector<double>>& y);

struct Collapse {
  double raw_spread = 0.0;       // curves in (tau, K)
  double rescaled_spread = 0.0;  // curves in (tau/tau_c, tau_c^alpha K)
  double quality = 0.0;          // rescaled / raw
};
Collapse collapse_quality(const std::vector<Curve>& curves, const std::vector<double>& tau_c, double alpha);

// alpha minimising the rescaled spread (GSL Brent minimiser on [lo, hi]).
double fit_alpha(const std::vector<Curve>& curves, const std::vector<double>& tau_c, double lo = 0.0,
                 double hi = 5.0);

}  // namespace granref::analysis
