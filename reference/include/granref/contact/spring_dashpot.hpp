#pragma once
// The normal contact law of granref: a linear spring-dashpot (frictionless).
//
//   overlap       delta = d - r           (> 0 in contact; r = |x_j - x_i|)
//   unit normal   n = (x_j - x_i) / r     (from i to j)
//   normal speed  v_n = (v_j - v_i) . n   (< 0 while approaching)
//   force on j    F = f_n n,  f_n = k_n delta - eta v_n;   force on i: -F
//   elastic energy          U = k_n delta^2 / 2
//   dissipation rate        P = -(f_n - k_n delta) v_n   (= eta v_n^2 unclamped)
//
// Units: k_n in k_m/d, eta in sqrt(m k_m), forces in k_m d. Valid for small
// overlaps (delta << d; the engines stop a run past IntegrateParams::max_overlap).
// With clamp = true the force is never attractive (f_n >= 0); the contact then
// ends early and the realised restitution exceeds e (restitution_clamped()).
//
// eta is fixed per contact from the target restitution e and that contact's
// reduced mass m_eff (docs/model.md "Contact law"), so an isolated unclamped
// collision rebounds with restitution exactly e in continuous time.
#include <cmath>

namespace granref::contact {

struct Evaluation {
  double f_n;  // normal force magnitude on j along n (positive: repulsive)
  double U;    // elastic energy of the contact
  double P;    // rate of energy dissipation by the dashpot (>= 0 unless clamping binds)
};

inline Evaluation spring_dashpot(double delta, double v_n, double k_n, double eta, bool clamp) {
  const double f_elastic = k_n * delta;
  const double f_free = f_elastic - eta * v_n;
  // No branch (a loop over contacts vectorises): the comparison is made
  // whatever clamp says, and the value selected.
  const bool attractive = f_free < 0.0;
  const double f_n = clamp && attractive ? 0.0 : f_free;
  return {f_n, 0.5 * f_elastic * delta, -(f_n - f_elastic) * v_n};
}

// zeta = -ln e / sqrt(pi^2 + ln^2 e): damping ratio giving restitution e.
inline double damping_ratio(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}
// eta = 2 zeta sqrt(m_eff k_n)
inline double eta_for(double e, double m_eff, double k_n) {
  return 2.0 * damping_ratio(e) * std::sqrt(m_eff * k_n);
}
// Damped half-period t_c = pi / sqrt(k_n/m_eff - (eta/(2 m_eff))^2): the
// duration of an unclamped contact.
inline double contact_time(double k_n, double eta, double m_eff) {
  const double beta = eta / (2.0 * m_eff);
  return M_PI / std::sqrt(k_n / m_eff - beta * beta);
}
// Continuous-time restitution of an unclamped collision: exp(-pi beta/omega).
inline double restitution(double k_n, double eta, double m_eff) {
  const double beta = eta / (2.0 * m_eff);
  const double omega = std::sqrt(k_n / m_eff - beta * beta);
  return std::exp(-M_PI * beta / omega);
}
// Restitution with the force clamped to f_n >= 0: the contact ends when
// k_n delta = eta v_n, at omega t = pi - phi (docs/model.md "Contact law"):
//   phi = atan(2 beta omega / (omega^2 - beta^2)),  e = exp(-(beta/omega)(pi - phi)).
inline double restitution_clamped(double k_n, double eta, double m_eff) {
  const double beta = eta / (2.0 * m_eff);
  const double omega = std::sqrt(k_n / m_eff - beta * beta);
  const double phi = std::atan2(2.0 * beta * omega, omega * omega - beta * beta);
  return std::exp(-(beta / omega) * (M_PI - phi));
}
// Reduced mass from inverse masses (0 for an immovable body).
inline double reduced_mass(double inv_m_i, double inv_m_j) { return 1.0 / (inv_m_i + inv_m_j); }

}  // namespace granref::contact
