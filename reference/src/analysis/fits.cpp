#include "granref/analysis/fits.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit_nlinear.h>

namespace granref::analysis {

double eq1(const Eq1Params& p, double tau) {
  return p.A * std::pow(tau, -p.psi1) * std::pow(tau / p.tau_c + 1.0, p.psi1 - p.psi2);
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& s_y) {
  LineFit f;
  f.n = int(x.size());
  if (f.n < 3 || y.size() != x.size()) throw std::invalid_argument("fit_line: needs >= 3 points (x, y of equal length)");
  double c0, c1, cov00, cov01, cov11, chisq;
  if (s_y.empty()) {
    gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &chisq);
    // gsl_fit_linear already scales the covariance by the residual variance.
  } else {
    std::vector<double> w(s_y.size());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = 1.0 / (s_y[i] * s_y[i]);
    gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &chisq);
  }
  f.c0 = c0; f.c1 = c1; f.se_c0 = std::sqrt(cov00); f.se_c1 = std::sqrt(cov11);
  return f;
}

PowerLawFit fit_power_law(const std::vector<double>& tau, const std::vector<double>& K, double lo, double hi,
                          const std::vector<double>& s_log) {
  std::vector<double> x, y, s;
  for (std::size_t i = 0; i < tau.size(); ++i)
    if (tau[i] >= lo && tau[i] <= hi && K[i] > 0) {
      x.push_back(std::log(tau[i]));
      y.push_back(std::log(K[i]));
      if (!s_log.empty()) s.push_back(s_log[i]);
    }
  if (x.size() < 3) throw std::invalid_argument("fit_power_law: fewer than 3 points with K > 0 in the window");
  const LineFit l = fit_line(x, y, s);
  return {-l.c1, l.se_c1, std::exp(l.c0), l.n};
}

JointPowerLaw fit_power_law_joint(const std::vector<Curve>& curves) {
  const std::size_t m = curves.size();
  if (m < 1) throw std::invalid_argument("fit_power_law_joint: needs at least one curve");
  std::vector<std::vector<double>> lx(m), ly(m);
  std::vector<double> mx(m, 0.0), my(m, 0.0);
  JointPowerLaw r;
  for (std::size_t k = 0; k < m; ++k) {
    const Curve& c = curves[k];
    if (c.K.size() != c.tau.size()) throw std::invalid_argument("fit_power_law_joint: tau and K differ in length");
    for (std::size_t i = 0; i < c.tau.size(); ++i) {
      if (!(c.tau[i] > 0 && c.K[i] > 0)) throw std::invalid_argument("fit_power_law_joint: tau and K must be > 0");
      lx[k].push_back(std::log(c.tau[i]));
      ly[k].push_back(std::log(c.K[i]));
    }
    if (lx[k].size() < 2) throw std::invalid_argument("fit_power_law_joint: a curve has fewer than 2 points");
    for (std::size_t i = 0; i < lx[k].size(); ++i) { mx[k] += lx[k][i]; my[k] += ly[k][i]; }
    mx[k] /= double(lx[k].size());
    my[k] /= double(lx[k].size());
    r.n += int(lx[k].size());
  }
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < m; ++k)
    for (std::size_t i = 0; i < lx[k].size(); ++i) {
      sxx += (lx[k][i] - mx[k]) * (lx[k][i] - mx[k]);
      sxy += (lx[k][i] - mx[k]) * (ly[k][i] - my[k]);
    }
  if (!(sxx > 0)) throw std::invalid_argument("fit_power_law_joint: every curve has a single tau");
  const double slope = sxy / sxx;
  double rss = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    r.B.push_back(std::exp(my[k] - slope * mx[k]));
    for (std::size_t i = 0; i < lx[k].size(); ++i) {
      const double d = ly[k][i] - my[k] - slope * (lx[k][i] - mx[k]);
      rss += d * d;
    }
  }
  const int dof = r.n - int(m) - 1;
  if (dof < 1) throw std::invalid_argument("fit_power_law_joint: no more points than parameters");
  r.psi = -slope;
  r.se_psi = std::sqrt(rss / dof / sxx);
  for (std::size_t k = 0; k < m; ++k) r.se_ln_B.push_back(std::sqrt(rss / dof * (1.0 / double(lx[k].size()) + mx[k] * mx[k] / sxx)));
  r.rms_log = std::sqrt(rss / r.n);
  return r;
}

DecayFit fit_decay(const std::vector<double>& t, const std::vector<double>& K) {
  if (t.size() < 4 || K.size() != t.size()) throw std::invalid_argument("fit_decay: needs >= 4 points");
  std::vector<double> y;
  for (double k : K) {
    if (!(k > 0)) throw std::invalid_argument("fit_decay: K must be > 0");
    y.push_back(std::log(k));
  }
  auto line_at = [&](double u) {  // u = ln t0
    std::vector<double> x;
    for (double ti : t) x.push_back(std::log1p(ti * std::exp(-u)));
    return fit_line(x, y);
  };
  auto rss = [&](double u) {
    const LineFit l = line_at(u);
    double r = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double d = l.c0 + l.c1 * std::log1p(t[i] * std::exp(-u)) - y[i];
      r += d * d;
    }
    return r;
  };
  const double lo0 = std::log(*std::min_element(t.begin(), t.end())) - 7.0;
  const double hi0 = std::log(*std::max_element(t.begin(), t.end()));
  double best = lo0, f_best = rss(lo0);
  for (int k = 1; k <= 100; ++k) {
    const double u = lo0 + (hi0 - lo0) * k / 100.0, f = rss(u);
    if (f < f_best) { f_best = f; best = u; }
  }
  double a = best - (hi0 - lo0) / 100.0, b = best + (hi0 - lo0) / 100.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 80; ++it) {  // golden section
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (rss(c) < rss(d)) b = d; else a = c;
  }
  const double u = 0.5 * (a + b);
  const LineFit l = line_at(u);
  DecayFit f;
  f.A = std::exp(l.c0);
  f.psi = -l.c1;
  f.se_psi = l.se_c1;
  f.t0 = std::exp(u);
  f.n = l.n;
  f.rms_log = std::sqrt(rss(u) / double(t.size()));
  return f;
}

namespace {

// Parameters of curve k inside the joint vector: [psi1, psi2, lnA_0, u_0, lnA_1, u_1, ...].
struct Data {
  const std::vector<Curve>* curves;
};

double model_log(double lnA, double psi1, double psi2, double u, double tau) {
  return lnA - psi1 * std::log(tau) + (psi1 - psi2) * std::log1p(tau * std::exp(-u));
}

int residuals(const gsl_vector* x, void* params, gsl_vector* f) {
  const auto& curves = *static_cast<Data*>(params)->curves;
  const double psi1 = gsl_vector_get(x, 0), psi2 = gsl_vector_get(x, 1);
  std::size_t row = 0;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const double lnA = gsl_vector_get(x, 2 + 2 * k), u = gsl_vector_get(x, 3 + 2 * k);
    const Curve& c = curves[k];
    for (std::size_t i = 0; i < c.tau.size(); ++i, ++row) {
      const double s = c.s_log.empty() ? 1.0 : c.s_log[i];
      gsl_vector_set(f, row, (model_log(lnA, psi1, psi2, u, c.tau[i]) - std::log(c.K[i])) / s);
    }
  }
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* x, void* params, gsl_matrix* J) {
  const auto& curves = *static_cast<Data*>(params)->curves;
  const double psi1 = gsl_vector_get(x, 0), psi2 = gsl_vector_get(x, 1);
  gsl_matrix_set_zero(J);
  std::size_t row = 0;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const double u = gsl_vector_get(x, 3 + 2 * k);
    const Curve& c = curves[k];
    for (std::size_t i = 0; i < c.tau.size(); ++i, ++row) {
      const double s = c.s_log.empty() ? 1.0 : c.s_log[i];
      const double r = c.tau[i] * std::exp(-u);  // tau / tau_c
      const double L = std::log1p(r);
      gsl_matrix_set(J, row, 0, (-std::log(c.tau[i]) + L) / s);
      gsl_matrix_set(J, row, 1, -L / s);
      gsl_matrix_set(J, row, 2 + 2 * k, 1.0 / s);
      gsl_matrix_set(J, row, 3 + 2 * k, -(psi1 - psi2) * r / (1.0 + r) / s);
    }
  }
  return GSL_SUCCESS;
}

struct Solution {
  std::vector<double> x, se;
  double chi2 = 0.0, rms_log = 0.0;
  int dof = 0, iterations = 0;
  bool converged = false;
  std::string message;
};

Solution solve(const std::vector<Curve>& curves, std::vector<double> x0) {
  std::size_t n = 0;
  bool weighted = false;
  for (const auto& c : curves) {
    if (c.tau.size() != c.K.size() || (!c.s_log.empty() && c.s_log.size() != c.tau.size()))
      throw std::invalid_argument("fit_eq1: tau, K and s_log must have equal lengths");
    for (std::size_t i = 0; i < c.tau.size(); ++i)
      if (!(c.tau[i] > 0) || !(c.K[i] > 0) || (!c.s_log.empty() && !(c.s_log[i] > 0)))
        throw std::invalid_argument("fit_eq1: tau, K and s_log must be > 0");
    n += c.tau.size();
    weighted = weighted || !c.s_log.empty();
  }
  const std::size_t p = x0.size();
  if (n <= p) throw std::invalid_argument("fit_eq1: more parameters than points");
  Data data{&curves};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residuals;
  fdf.df = jacobian;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &data;
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, p);
  gsl_vector_view xv = gsl_vector_view_array(x0.data(), p);
  gsl_set_error_handler_off();
  gsl_multifit_nlinear_init(&xv.vector, &fdf, w);
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(500, 1e-12, 1e-12, 1e-12, nullptr, nullptr, &info, w);
  Solution s;
  s.converged = status == GSL_SUCCESS;
  s.message = gsl_strerror(status);
  s.iterations = int(gsl_multifit_nlinear_niter(w));
  const gsl_vector* x = gsl_multifit_nlinear_position(w);
  const gsl_vector* f = gsl_multifit_nlinear_residual(w);
  double chi2;
  gsl_blas_ddot(f, f, &chi2);
  s.chi2 = chi2;
  s.dof = int(n - p);
  gsl_matrix* cov = gsl_matrix_alloc(p, p);
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, cov);
  const double scale = weighted ? 1.0 : chi2 / s.dof;
  for (std::size_t k = 0; k < p; ++k) {
    s.x.push_back(gsl_vector_get(x, k));
    s.se.push_back(std::sqrt(std::max(0.0, gsl_matrix_get(cov, k, k) * scale)));
  }
  // Unweighted rms of the log residual.
  double sum2 = 0.0;
  std::size_t row = 0;
  for (std::size_t k = 0; k < curves.size(); ++k)
    for (std::size_t i = 0; i < curves[k].tau.size(); ++i, ++row) {
      const double sw = curves[k].s_log.empty() ? 1.0 : curves[k].s_log[i];
      const double r = gsl_vector_get(f, row) * sw;
      sum2 += r * r;
    }
  s.rms_log = std::sqrt(sum2 / double(n));
  gsl_matrix_free(cov);
  gsl_multifit_nlinear_free(w);
  return s;
}

// Starting point from the two asymptotes: slopes over the first and last
// third of the curve in log-log, tau_c where the two lines cross.
Eq1Params initial_guess(const Curve& c) {
  std::vector<std::size_t> order(c.tau.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.tau[a] < c.tau[b]; });
  const std::size_t n = order.size(), third = std::max<std::size_t>(3, n / 3);
  auto line = [&](std::size_t from, std::size_t to) {
    std::vector<double> x, y;
    for (std::size_t k = from; k < to; ++k) {
      x.push_back(std::log(c.tau[order[k]]));
      y.push_back(std::log(c.K[order[k]]));
    }
    return fit_line(x, y);
  };
  const LineFit early = line(0, std::min(n, third)), late = line(n - std::min(n, third), n);
  Eq1Params g;
  g.psi1 = -early.c1;
  g.psi2 = -late.c1;
  const double lo = std::log(c.tau[order.front()]), hi = std::log(c.tau[order.back()]);
  double u = 0.5 * (lo + hi);
  if (std::abs(g.psi1 - g.psi2) > 0.05) u = (early.c0 - late.c0) / (g.psi1 - g.psi2);
  u = std::clamp(u, lo, hi);
  g.tau_c = std::exp(u);
  g.A = std::exp(early.c0);
  return g;
}

}  // namespace

Eq1Fit fit_eq1(const std::vector<double>& tau, const std::vector<double>& K, const std::vector<double>& s_log,
               const Eq1Params* guess) {
  const std::vector<Curve> curves = {{tau, K, s_log, ""}};
  const Eq1Params g = guess ? *guess : initial_guess(curves[0]);
  Solution best;
  bool have = false;
  // The asymptote guess, then tau_c at three points of the range: keep the best
  // converged solution (the problem is not convex in ln tau_c).
  const double lo = std::log(*std::min_element(tau.begin(), tau.end()));
  const double hi = std::log(*std::max_element(tau.begin(), tau.end()));
  for (double u : {std::log(g.tau_c), lo + 0.25 * (hi - lo), lo + 0.5 * (hi - lo), lo + 0.75 * (hi - lo)}) {
    Solution s = solve(curves, {g.psi1, g.psi2, std::log(g.A), u});
    if (!have || (s.converged && (!best.converged || s.chi2 < best.chi2))) { best = s; have = true; }
    if (guess) break;
  }
  Eq1Fit f;
  f.value = {std::exp(best.x[2]), best.x[0], best.x[1], std::exp(best.x[3])};
  f.se = {f.value.A * best.se[2], best.se[0], best.se[1], f.value.tau_c * best.se[3]};
  f.chi2 = best.chi2;
  f.dof = best.dof;
  f.rms_log = best.rms_log;
  f.iterations = best.iterations;
  f.converged = best.converged;
  f.message = best.message;
  return f;
}

JointFit fit_eq1_joint(const std::vector<Curve>& curves) {
  if (curves.empty()) throw std::invalid_argument("fit_eq1_joint: no curves");
  // Start from the single fits; a curve whose single fit did not converge
  // starts as one power law (psi1 = psi2 = its slope) with tau_c mid-range
  // (in ln tau), so that a degenerate single fit cannot throw the start off.
  std::vector<double> x0 = {0.0, 0.0};
  for (const auto& c : curves) {
    const Eq1Fit single = fit_eq1(c.tau, c.K, c.s_log);
    Eq1Params start = single.value;
    if (!single.converged) {
      const PowerLawFit pl = fit_power_law(c.tau, c.K, 0.0, INFINITY);
      const double lo = *std::min_element(c.tau.begin(), c.tau.end()), hi = *std::max_element(c.tau.begin(), c.tau.end());
      start.tau_c = std::sqrt(lo * hi);
      start.psi1 = start.psi2 = pl.psi;
      start.A = pl.B;
    }
    x0[0] += start.psi1 / double(curves.size());
    x0[1] += start.psi2 / double(curves.size());
    x0.push_back(std::log(start.A));
    x0.push_back(std::log(start.tau_c));
  }
  const Solution s = solve(curves, x0);
  JointFit j;
  j.psi1 = s.x[0]; j.psi2 = s.x[1]; j.se_psi1 = s.se[0]; j.se_psi2 = s.se[1];
  for (std::size_t k = 0; k < curves.size(); ++k) {
    j.A.push_back(std::exp(s.x[2 + 2 * k]));
    j.se_A.push_back(j.A.back() * s.se[2 + 2 * k]);
    j.tau_c.push_back(std::exp(s.x[3 + 2 * k]));
    j.se_tau_c.push_back(j.tau_c.back() * s.se[3 + 2 * k]);
  }
  j.chi2 = s.chi2; j.dof = s.dof; j.rms_log = s.rms_log; j.converged = s.converged; j.message = s.message;
  return j;
}

}  // namespace granref::analysis
