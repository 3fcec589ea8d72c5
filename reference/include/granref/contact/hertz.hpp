#pragma once
// The normal sub-model `hertz` (Silbert et al. 2001, model H; LAMMPS
// `pair_style gran/hertz/history`): the spring and the dashpot of `hooke`
// (spring_dashpot.hpp) both multiplied by sqrt(delta / d),
//
//   f_n = sqrt(delta/d) (k_n delta - eta v_n)                   on j along n
//   U   = (2/5) k_n delta^(5/2) / sqrt(d)                       (the spring's potential)
//   P   = -(f_n - sqrt(delta/d) k_n delta) v_n                  (= sqrt(delta/d) eta v_n^2 unclamped)
//
// and the tangential law's k_t and gamma_t likewise (contact_law.hpp).
// Signs and units as spring_dashpot.hpp: delta = d - r > 0 in contact, n from
// i to j, v_n < 0 approaching; k_n in k_m/d (the stiffness at delta = d),
// eta in sqrt(m k_m). eta comes from the damping slot as for hooke (with
// `restitution`: the hooke eta of e at this pair's m_eff, as Silbert uses one
// gamma_n for both models), so e is then not the realised restitution: a
// Hertzian dashpot's restitution rises as impacts slow, 1 - e ~ v^(1/5).
// Valid for delta << d. LAMMPS writes the factor as sqrt(delta R_i R_j /
// (R_i + R_j)) = sqrt(delta d / 4) for equal spheres, so its coefficients are
// granref's times 2/d (io/lammps_export.cpp converts them).
#include <cmath>

#include "granref/contact/spring_dashpot.hpp"

namespace granref::contact {

// The Hertzian factor s = sqrt(delta/d) and the evaluation; the factor is
// returned too, for the tangential law's stiffness and damping.
struct HertzEvaluation {
  Evaluation e;
  double s;
};
inline HertzEvaluation hertz_spring_dashpot(double delta, double v_n, double k_n, double eta, double d, bool clamp) {
  const double s = std::sqrt(delta / d);
  const double f_elastic = s * (k_n * delta);
  const double f_free = f_elastic - s * (eta * v_n);
  const bool attractive = f_free < 0.0;  // no branch: selected, as spring_dashpot does
  const double f_n = clamp && attractive ? 0.0 : f_free;
  return {{f_n, 0.4 * f_elastic * delta, -(f_n - f_elastic) * v_n}, s};
}

// The undamped contact of reduced mass m_eff at impact speed v: the force
// K delta^(3/2), K = k_n / sqrt(d), reaches delta_max = (5 m_eff v^2 / (4 K))^(2/5)
// and lasts t_c = 2 (delta_max / v) int_0^1 (1 - x^(5/2))^(-1/2) dx
//              = 2 (delta_max / v) (2/5) B(2/5, 1/2)          (B: Euler's beta function),
// so t_c ~ v^(-1/5).
inline double hertz_max_overlap(double k_n, double d, double m_eff, double v) {
  const double K = k_n / std::sqrt(d);
  return std::pow(5.0 * m_eff * v * v / (4.0 * K), 0.4);
}
inline double hertz_contact_time(double k_n, double d, double m_eff, double v) {
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * hertz_max_overlap(k_n, d, m_eff, v) / v * 0.4 * beta;
}

}  // namespace granref::contact
