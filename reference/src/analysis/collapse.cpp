#include "granref/analysis/collapse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include "granref/core/random.hpp"

namespace granref::analysis {

double alpha_of_psi1(double psi1) { return psi1 + psi1 / (1.0 + psi1); }

namespace {
// ln y at ln x = u by linear interpolation of a curve sorted in x.
double interp(const std::vector<double>& lx, const std::vector<double>& ly, double u) {
  const auto it = std::upper_bound(lx.begin(), lx.end(), u);
  if (it == lx.begin()) return ly.front();
  if (it == lx.end()) return ly.back();
  const std::size_t k = std::size_t(it - lx.begin());
  const double w = (u - lx[k - 1]) / (lx[k] - lx[k - 1]);
  return (1 - w) * ly[k - 1] + w * ly[k];
}

// ln x range covered by every curve (points with x, y > 0).
std::pair<double, double> common_range(const std::vector<std::vector<double>>& x,
                                       const std::vector<std::vector<double>>& y) {
  double lo = -INFINITY, hi = INFINITY;
  for (std::size_t k = 0; k < x.size(); ++k) {
    double a = INFINITY, b = -INFINITY;
    for (std::size_t i = 0; i < x[k].size(); ++i)
      if (x[k][i] > 0 && y[k][i] > 0) { a = std::min(a, std::log(x[k][i])); b = std::max(b, std::log(x[k][i])); }
    lo = std::max(lo, a);
    hi = std::min(hi, b);
  }
  return {lo, hi};
}
}  // namespace

double spread(const std::vector<std::vector<double>>& x, const std::vector<std::vector<double>>& y) {
  const std::size_t m = x.size();
  if (m < 2) throw std::invalid_argument("collapse: needs at least two curves");
  std::vector<std::vector<double>> lx(m), ly(m);
  for (std::size_t k = 0; k < m; ++k) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < x[k].size(); ++i)
      if (x[k][i] > 0 && y[k][i] > 0) order.push_back(i);
    if (order.size() < 2) throw std::invalid_argument("collapse: a curve has fewer than two positive points");
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[k][a] < x[k][b]; });
    for (std::size_t i : order) { lx[k].push_back(std::log(x[k][i])); ly[k].push_back(std::log(y[k][i])); }
  }
  const auto [lo, hi] = common_range(x, y);
  if (!(hi > lo)) throw std::invalid_argument("collapse: the curves share no range of x");
  const int n_grid = 64;
  double total = 0.0;
  for (int g = 0; g < n_grid; ++g) {
    const double u = lo + (hi - lo) * (g + 0.5) / n_grid;
    double mean = 0.0, m2 = 0.0;
    for (std::size_t k = 0; k < m; ++k) mean += interp(lx[k], ly[k], u) / double(m);
    for (std::size_t k = 0; k < m; ++k) {
      const double d = interp(lx[k], ly[k], u) - mean;
      m2 += d * d;
    }
    total += m2 / double(m - 1);
  }
  return total / n_grid;
}

static std::pair<std::vector<std::vector<double>>, std::vector<std::vector<double>>> rescaled(
    const std::vector<Curve>& curves, const std::vector<double>& tau_c, double alpha) {
  std::vector<std::vector<double>> x, y;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    x.emplace_back();
    y.emplace_back();
    const double f = std::pow(tau_c[k], alpha);
    for (std::size_t i = 0; i < curves[k].tau.size(); ++i) {
      x.back().push_back(curves[k].tau[i] / tau_c[k]);
      y.back().push_back(f * curves[k].K[i]);
    }
  }
  return {x, y};
}

NoiseFloor noise_floor(const std::vector<Curve>& curves, const std::vector<Eq1Params>& models, double params_per_curve,
                       const std::vector<double>& tau_c, double alpha) {
  const std::size_t m = curves.size();
  if (m < 2 || models.size() != m || tau_c.size() != m)
    throw std::invalid_argument("noise floor: needs two or more curves, one model and one tau_c each");
  NoiseFloor r;
  for (std::size_t k = 0; k < m; ++k) {
    double ss = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < curves[k].tau.size(); ++i)
      if (curves[k].tau[i] > 0 && curves[k].K[i] > 0) {
        ss += std::pow(std::log(curves[k].K[i]) - std::log(eq1(models[k], curves[k].tau[i])), 2);
        ++n;
      }
    if (!(double(n) > params_per_curve))
      throw std::invalid_argument("noise floor: a curve has no more points than parameters");
    r.floor += ss / (double(n) - params_per_curve) / double(m);
  }
  const auto [xs, ys] = rescaled(curves, tau_c, alpha);
  const auto [lo, hi] = common_range(xs, ys);
  r.n_points = std::numeric_limits<int>::max();
  for (std::size_t k = 0; k < m; ++k) {
    int n = 0;
    for (std::size_t i = 0; i < xs[k].size(); ++i)
      if (xs[k][i] > 0 && ys[k][i] > 0 && std::log(xs[k][i]) >= lo && std::log(xs[k][i]) <= hi) ++n;
    r.n_points = std::min(r.n_points, n);
  }
  if (r.n_points < 1) throw std::invalid_argument("noise floor: the rescaled curves share no bin");
  r.bound = r.floor * (1.0 + 3.0 * std::sqrt(2.0 / (double(m - 1) * r.n_points)));
  return r;
}

std::string collapse_verdict(const Collapse& c, const NoiseFloor& n) {
  if (c.rescaled_spread > n.bound) return "no collapse";
  if (c.raw_spread <= n.bound) return "raw curves agree within noise";
  return "collapse";
}

FitFreeCollapse fit_free_collapse(const std::vector<Curve>& curves, const std::vector<double>& tau_scale, double alpha,
                                  const std::vector<Eq1Params>& models, double params_per_curve) {
  if (curves.size() < 2 || tau_scale.size() != curves.size())
    throw std::invalid_argument("fit-free collapse: two or more curves, one time scale each");
  for (double t : tau_scale)
    if (!(std::isfinite(t) && t > 0)) throw std::invalid_argument("fit-free collapse: a curve without its time scale");
  FitFreeCollapse f;
  f.collapse = collapse_quality(curves, tau_scale, alpha);
  f.noise = noise_floor(curves, models, params_per_curve, tau_scale, alpha);
  f.verdict = collapse_verdict(f.collapse, f.noise);
  const std::size_t m = curves.size();
  std::vector<std::size_t> perm(m);
  std::iota(perm.begin(), perm.end(), 0);
  int at_least_as_good = 0, within = 0;
  auto score = [&](const std::vector<std::size_t>& p) {
    std::vector<double> t(m);
    bool identity = true;
    for (std::size_t k = 0; k < m; ++k) { t[k] = tau_scale[p[k]]; identity &= t[k] == tau_scale[k]; }
    if (identity) return;  // the true assignment (or one equal to it) is no control
    const double s = collapse_quality(curves, t, alpha).rescaled_spread;
    ++f.n_shuffled;
    at_least_as_good += s <= f.collapse.rescaled_spread;
    within += s <= f.noise.bound;
  };
  if (m <= 7) {
    while (std::next_permutation(perm.begin(), perm.end())) score(perm);
  } else {
    Rng rng(20261224, 37);
    for (int draw = 0; draw < 5000; ++draw) {
      for (std::size_t k = m - 1; k > 0; --k) std::swap(perm[k], perm[std::size_t(rng.uniform() * double(k + 1))]);
      score(perm);
    }
  }
  if (f.n_shuffled > 0) {
    f.p_shuffled = double(at_least_as_good) / f.n_shuffled;
    f.shuffled_pass_share = double(within) / f.n_shuffled;
  }
  f.verdict_with_control = f.verdict;
  if (f.verdict == "collapse" && !(f.p_shuffled < 0.05))
    f.verdict_with_control = "no verdict: the shuffled times collapse the curves as well";
  return f;
}

std::string why_tau_c_undetermined(bool converged, const std::vector<double>& tau_c,
                                   const std::vector<double>& se_tau_c) {
  if (!converged) return "the fit giving tau_c did not converge";
  if (se_tau_c.size() != tau_c.size()) throw std::invalid_argument("tau_c: one standard error per tau_c");
  std::size_t n = 0;
  for (std::size_t k = 0; k < tau_c.size(); ++k) n += !(std::isfinite(tau_c[k]) && tau_c[k] > 0 && se_tau_c[k] < tau_c[k]);
  if (n == 0) return "";
  return std::to_string(n) + " of " + std::to_string(tau_c.size()) + " tau_c have a standard error beyond their value";
}

std::string raw_verdict(double raw_spread, const NoiseFloor& n) {
  return std::string("tau_c not determined: raw curves ") +
         (raw_spread <= n.bound ? "agree within noise" : "differ beyond noise");
}

double raw_spread(const std::vector<Curve>& curves) {
  std::vector<std::vector<double>> x, y;
  for (const auto& c : curves) { x.push_back(c.tau); y.push_back(c.K); }
  return spread(x, y);
}

Collapse collapse_quality(const std::vector<Curve>& curves, const std::vector<double>& tau_c, double alpha) {
  if (tau_c.size() != curves.size()) throw std::invalid_argument("collapse: one tau_c per curve");
  Collapse r;
  r.raw_spread = raw_spread(curves);
  const auto [xs, ys] = rescaled(curves, tau_c, alpha);
  r.rescaled_spread = spread(xs, ys);
  r.quality = r.raw_spread > 0 ? r.rescaled_spread / r.raw_spread : 0.0;
  return r;
}

double fit_alpha(const std::vector<Curve>& curves, const std::vector<double>& tau_c, double lo, double hi) {
  struct Ctx { const std::vector<Curve>* c; const std::vector<double>* t; };
  Ctx ctx{&curves, &tau_c};
  gsl_function F;
  F.function = [](double a, void* p) {
    const auto* c = static_cast<Ctx*>(p);
    const auto [xs, ys] = rescaled(*c->c, *c->t, a);
    return spread(xs, ys);
  };
  F.params = &ctx;
  // Brent needs a bracket f(m) < f(lo), f(hi): scan for the grid minimum first.
  const int n = 50;
  double best = lo, fbest = INFINITY;
  for (int k = 0; k <= n; ++k) {
    const double a = lo + (hi - lo) * k / n, fa = F.function(a, &ctx);
    if (fa < fbest) { fbest = fa; best = a; }
  }
  const double h = (hi - lo) / n;
  const double a_lo = std::max(lo, best - h), a_hi = std::min(hi, best + h);
  if (!(F.function(a_lo, &ctx) > fbest && F.function(a_hi, &ctx) > fbest)) return best;  // minimum at an end
  gsl_set_error_handler_off();
  gsl_min_fminimizer* s = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  gsl_min_fminimizer_set(s, &F, best, a_lo, a_hi);
  for (int it = 0; it < 100; ++it) {
    gsl_min_fminimizer_iterate(s);
    if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(s), gsl_min_fminimizer_x_upper(s), 1e-10, 0.0) == GSL_SUCCESS)
      break;
  }
  const double a = gsl_min_fminimizer_x_minimum(s);
  gsl_min_fminimizer_free(s);
  return a;
}

}  // namespace granref::analysis
