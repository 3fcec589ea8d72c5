#pragma once
// A speed-dependent dashpot, for the toy model's imposed epsilon (docs/analysis.md
// "The toy model"): the linear spring of spring_dashpot.hpp with
//
//   f_n = k_n delta - eta (|v_n| / v_ref)^(2 eps) v_n          (eps >= 0)
//
// Units and signs as in spring_dashpot.hpp; v_ref in d / sqrt(m/k_m).
// Why this law: for weak damping the energy lost in one collision of impact
// speed v0 (v_n = -v0 cos(omega t) during the half-period pi/omega) is
//   Delta E = eta v_ref^(-2 eps) v0^(2 + 2 eps) B(eps) / omega,
//   B(eps) = int_0^pi |cos|^(2 + 2 eps) = sqrt(pi) Gamma(3/2 + eps) / Gamma(2 + eps),
// so the relative loss is Delta E / E = loss_at_vref (v0/v_ref)^(2 eps), i.e.
// the loss per collision scales as K^(1 + eps) with no contact history.
// eps = 0 is the linear law (B = pi/2, 1 - e^2 = pi eta/(m_eff omega) to first order).
// Validity: weak damping, loss_at(v0) << 1; above it the law still holds as
// written but the K^(1+eps) scaling acquires corrections of order loss^2.
#include <cmath>

#include "granref/contact/spring_dashpot.hpp"

namespace granref::contact {

inline Evaluation spring_power_dashpot(double delta, double v_n, double k_n, double eta, double two_eps,
                                       double v_ref, bool clamp) {
  const double eta_eff = eta * std::pow(std::abs(v_n) / v_ref, two_eps);
  return spring_dashpot(delta, v_n, k_n, eta_eff, clamp);
}

// Relative energy loss of one collision at impact speed v0, to first order in eta.
inline double power_dashpot_loss(double eta, double eps, double v0, double v_ref, double m_eff, double k_n) {
  const double omega = std::sqrt(k_n / m_eff);
  const double B = std::sqrt(M_PI) * std::tgamma(1.5 + eps) / std::tgamma(2.0 + eps);
  return 2.0 * eta * std::pow(v0 / v_ref, 2.0 * eps) * B / (m_eff * omega);
}

}  // namespace granref::contact
