#pragma once
// Fits of the paper's relaxation law (Eq. 1),
//   K(tau) = A tau^-psi1 (tau/tau_c + 1)^(psi1 - psi2),
// by GSL nonlinear least squares (trust region, analytic Jacobian) in log
// space: the residuals are (ln K_model - ln K_i) / s_i with s_i the error of
// ln K_i (sem_i / K_i), so every decade of tau weighs alike. Parameters are
// fitted as (ln A, psi1, psi2, ln tau_c), which keeps A and tau_c positive.
//
// Errors: with given s_i the covariance is (J^T J)^-1 (the s_i are taken as
// the true errors); without (all s_i = 1) it is scaled by chi^2/dof, the
// usual estimate when the noise level is unknown. Standard errors of A and
// tau_c follow by the delta method (se(A) = A se(ln A)).
#include <string>
#include <vector>

namespace granref::analysis {

struct Eq1Params {
  double A = 1.0, psi1 = 1.3, psi2 = 1.8, tau_c = 7000.0;
};
double eq1(const Eq1Params& p, double tau);

struct Eq1Fit {
  Eq1Params value, se;
  double chi2 = 0.0;      // sum of squared weighted residuals
  int dof = 0;
  double rms_log = 0.0;   // rms of ln K_model - ln K_i (unweighted): the fit residual in log space
  int iterations = 0;
  bool converged = false;
  std::string message;    // GSL's status when not converged
};

// tau, K > 0; s_log (may be empty: unweighted) the errors of ln K.
Eq1Fit fit_eq1(const std::vector<double>& tau, const std::vector<double>& K, const std::vector<double>& s_log = {},
               const Eq1Params* guess = nullptr);

// Joint fit over several curves: psi1, psi2 shared, A and tau_c per curve.
struct Curve {
  std::vector<double> tau, K, s_log;  // s_log empty: unweighted
  std::string name;
};
struct JointFit {
  double psi1 = 0.0, psi2 = 0.0, se_psi1 = 0.0, se_psi2 = 0.0;
  std::vector<double> A, tau_c, se_A, se_tau_c;
  double chi2 = 0.0, rms_log = 0.0;
  int dof = 0;
  bool converged = false;
  std::string message;
};
JointFit fit_eq1_joint(const std::vector<Curve>& curves);

// K = B tau^-psi over tau in [lo, hi]: weighted linear least squares of ln K
// on ln tau (GSL gsl_fit_wlinear); unweighted errors scaled by chi^2/dof.
struct PowerLawFit {
  double psi = 0.0, se_psi = 0.0, B = 0.0;
  int n = 0;
};
PowerLawFit fit_power_law(const std::vector<double>& tau, const std::vector<double>& K, double lo, double hi,
                          const std::vector<double>& s_log = {});

// One power law shared by several curves: K_k(tau) = B_k tau^-psi, psi
// common, B_k per curve (Eq. 1 with tau_c beyond the data). Linear least
// squares in (ln tau, ln K), unweighted: with x, y each curve's ln tau, ln K
// less that curve's means, psi = -sum x y / sum x^2 over all points, and
// se_psi^2 = s^2 / sum x^2 with s^2 = RSS / (N - m - 1) (N points, m curves,
// m + 1 parameters). ln B_k = ybar_k + psi xbar_k (ybar_k, xbar_k: curve
// k's mean ln K and ln tau), and since ybar_k and the slope are uncorrelated
// (the slope is fitted to centred data), se(ln B_k)^2 = s^2 (1/n_k +
// xbar_k^2 / sum x^2), n_k the curve's points. The s_log of the curves are
// not used.
struct JointPowerLaw {
  double psi = 0.0, se_psi = 0.0, rms_log = 0.0;
  std::vector<double> B, se_ln_B;
  int n = 0;  // points
};
JointPowerLaw fit_power_law_joint(const std::vector<Curve>& curves);

// K = A (1 + t/t0)^-psi: the toy model's decay (Eq. 1 with psi1 = 0). For
// each t0 the rest is a straight line in (ln(1 + t/t0), ln K); t0 is found by
// minimising the residual over ln t0 (a scan, then golden-section refinement),
// and se_psi is the line fit's at the best t0.
struct DecayFit {
  double A = 0.0, psi = 0.0, t0 = 0.0, se_psi = 0.0, rms_log = 0.0;
  int n = 0;
};
DecayFit fit_decay(const std::vector<double>& t, const std::vector<double>& K);

// Straight line y = c0 + c1 x by least squares (weights optional), with
// standard errors: the exponent of a log-log scaling (Delta K against K).
struct LineFit {
  double c0 = 0.0, c1 = 0.0, se_c0 = 0.0, se_c1 = 0.0;
  int n = 0;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& s_y = {});

}  // namespace granref::analysis
