#pragma once
// The normal sub-model `hertz_material` from material constants, with the
// damping `tsuji` (LAMMPS `pair_style granular ... hertz/material E e nu
// damping tsuji`, Tsuji, Tanaka & Ishida 1992):
//
//   E*     1 / ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)     the pair's effective modulus
//   R*     R_i R_j / (R_i + R_j)  (a wall: R_i)            its reduced radius
//   a      sqrt(delta R*)                                 the contact radius
//   k      (4/3) E* a                                     the normal stiffness at delta
//   f_n    k delta - eta v_n,  eta = alpha(e) sqrt(m_eff k)           on j along n
//   U      (2/5) k delta^2 = (8/15) E* sqrt(R*) delta^(5/2)         the spring's potential
//   P      -(f_n - k delta) v_n                           the dashpot's dissipation rate
//
// Signs as spring_dashpot.hpp: delta > 0 in contact, n from i to j, v_n =
// (v_j - v_i) . n < 0 approaching. Units: E in force per area of the case's
// units (SI for the field's benchmarks), m_eff in mass, R in length. Valid
// for delta << R*. The dashpot grows as the spring stiffens (eta ~ a^(1/2)),
// so the restitution does not depend on the impact speed; Tsuji's alpha(e)
// (a fit, below) makes it close to e. The exact restitution of a given alpha
// is the damped Hertzian oscillator's, whatever E*, R*, m_eff and v:
// tsuji_restitution() integrates it.
#include <cmath>

#include "granref/contact/spring_dashpot.hpp"

namespace granref::contact {

// Tsuji's damping coefficient for a restitution e: the polynomial fit LAMMPS
// pair granular uses, alpha = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 +
// 27.467 e^4 - 18.022 e^5 + 4.8218 e^6 (e in (0, 1]; alpha(1) ~ 0.0036, not 0).
inline double tsuji_alpha(double e) {
  const double e2 = e * e, e3 = e2 * e, e4 = e3 * e, e5 = e4 * e, e6 = e5 * e;
  return 1.2728 - 4.2783 * e + 11.087 * e2 - 22.348 * e3 + 27.467 * e4 - 18.022 * e5 + 4.8218 * e6;
}

// The pair's effective Young's and shear moduli from its materials' (E, nu).
inline double effective_modulus(double E_i, double nu_i, double E_j, double nu_j) {
  return 1.0 / ((1.0 - nu_i * nu_i) / E_i + (1.0 - nu_j * nu_j) / E_j);
}
inline double effective_shear_modulus(double E_i, double nu_i, double E_j, double nu_j) {
  return 1.0 / (2.0 * (2.0 - nu_i) * (1.0 + nu_i) / E_i + 2.0 * (2.0 - nu_j) * (1.0 + nu_j) / E_j);
}

struct HertzMaterialEvaluation {
  Evaluation e;
  double a;    // the contact radius sqrt(delta R*), for the tangential law's k_t = 8 G* a
  double eta;  // the dashpot's coefficient at this overlap, alpha sqrt(m_eff k); the tangential one's scale
};

// k_hertz = (4/3) E*, computed once per pair of materials as (4.0 / 3.0) * E*.
inline HertzMaterialEvaluation hertz_material_tsuji(double delta, double v_n, double k_hertz, double R_star,
                                                    double m_eff, double alpha, bool clamp) {
  const double a = std::sqrt(delta * R_star);
  const double k = k_hertz * a;
  const double f_elastic = k * delta;
  const double eta = alpha * std::sqrt(m_eff * k);
  const double f_free = f_elastic - eta * v_n;
  const bool attractive = f_free < 0.0;  // no branch: selected, as spring_dashpot does
  const double f_n = clamp && attractive ? 0.0 : f_free;
  return {{f_n, 0.4 * f_elastic * delta, -(f_n - f_elastic) * v_n}, a, eta};
}

// The restitution of the tsuji dashpot alpha on a Hertzian contact: in the
// units delta = x delta_0, t = s t_0 that scale E*, R*, m_eff and v out
// (delta_0 = (m_eff v^2 / (k_H))^(2/5), k_H = (4/3) E* sqrt(R*)), the collision
// x'' = -x^(3/2) - alpha x^(1/4) x', x(0) = 0, x'(0) = 1, ends where x returns
// to 0 (unclamped) or where the force does (clamped), at speed -e. Integrated
// by classical Runge-Kutta at 20000 steps over the contact; its own error is
// below 1e-9 (halving the step moves e by less).
double tsuji_restitution(double alpha, bool clamp);

// The whole scaled collision of the same equation: the restitution e, the
// deepest overlap x_max and its time s_max, the contact's duration s_c (until
// x returns to 0; with clamp the force ends first, at a small overlap, and the
// spheres fly apart freely from there), in the units delta_0 and
// t_0 = delta_0 / v. Undamped (alpha = 0) they are Hertz's closed forms:
// x_max = (5/4)^(2/5), s_max = s_c / 2 = 1.4716 x_max. The same Runge-Kutta
// steps as tsuji_restitution (which returns its e); x_max and s_max from the
// step where x' changes sign, refined by cubic Hermite interpolation (error
// O(h^4), far below 1e-9 at this h).
struct TsujiCollision {
  double e = 0.0, x_max = 0.0, s_max = 0.0, s_c = 0.0;
};
TsujiCollision tsuji_collision(double alpha, bool clamp);

}  // namespace granref::contact
