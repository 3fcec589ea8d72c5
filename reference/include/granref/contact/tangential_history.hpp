#pragma once
// The tangential sub-model `history`: Silbert's shear spring with a Coulomb
// limit, as LAMMPS `pair_style gran/hooke/history` implements it, written in
// granref's own conventions (docs/model.md "Friction").
//
//   n        unit normal from i to j
//   R_i, R_j radii (d/2 for every sphere here)
//   v_t      tangential velocity of j's surface relative to i's at the contact:
//            v_t = (v_j - v_i) - ((v_j - v_i).n) n - (R_i w_i + R_j w_j) x n
//   xi       shear displacement of j relative to i, the contact's history:
//            xi <- xi + v_t dt, then projected on the tangent plane of the
//            current n (xi <- xi - (xi.n) n), as gran/hooke/history does
//            (pair granular instead rotates xi and keeps |xi|; the two differ
//            by O(|xi| theta^2) per step, theta the normal's turn in one step)
//   F_t      tangential force on j: F_t = -k_t xi - m_eff gamma_t v_t; on i: -F_t
//   Coulomb  if |F_t| > mu |f_n| (f_n the whole normal force, dashpot included):
//            F_t <- F_t mu |f_n| / |F_t| and xi is reset so that the law gives
//            that force: xi <- (mu |f_n|/|F_t|)(xi + m_eff gamma_t v_t/k_t) - m_eff gamma_t v_t/k_t
//   torques  on i: -R_i n x F_t, on j: -R_j n x F_t (the force on each sphere,
//            applied at its contact point R n from its centre: R_i n for i,
//            -R_j n for j); they turn a sliding sphere toward rolling
//   energies U_t = k_t |xi|^2 / 2 (after the update); P_t = m_eff gamma_t |v_t|^2
//            (scaled like F_t when sliding), the dashpot's dissipation rate;
//            E_slide = k_t (|xi_p|^2 - |xi|^2) / 2, xi_p the projected trial:
//            the spring energy the Coulomb cut removed in this evaluation
//   near     |F_t| (before the cut) > near_limit_share mu |f_n|: a contact at or
//            near its Coulomb limit (sliding ones included), an observable of
//            how close the backbone is to yielding
//
// Units: k_t in k_m/d, gamma_t in 1/time (per unit reduced mass, as LAMMPS),
// xi in d. Valid while the contact turns little per step (theta << 1) and
// overlaps stay small. dt = 0 evaluates the forces of a state without
// advancing its history (an observation).
#include <cmath>

#include "granref/contact/history_step.hpp"
#include "granref/core/contact_model.hpp"

namespace granref::contact {

// A contact counts as near its Coulomb limit when |F_t| > this share of mu |f_n|.
inline constexpr double near_limit_share = 0.9;

struct TangentialResult {
  double Fx, Fy, Fz;     // force on j
  double xi[3];          // the contact's history after this evaluation
  double U_t, P_t, E_slide;
  bool sliding;
  bool near_limit;       // |F_t| > near_limit_share mu |f_n| (sliding contacts included)
};

// n: unit normal i -> j; dv: v_j - v_i; wsum: R_i w_i + R_j w_j; f_n: the
// normal force (positive repulsive); xi_old: the history, nullptr for a new contact.
inline TangentialResult tangential_history(const TangentialParams& t, const double n[3], const double dv[3],
                                           double v_n, const double wsum[3], double f_n, double m_eff,
                                           const double* xi_old, double dt) {
  TangentialResult r;
  // v_t = dv - v_n n - wsum x n
  const double vtx = dv[0] - v_n * n[0] - (wsum[1] * n[2] - wsum[2] * n[1]);
  const double vty = dv[1] - v_n * n[1] - (wsum[2] * n[0] - wsum[0] * n[2]);
  const double vtz = dv[2] - v_n * n[2] - (wsum[0] * n[1] - wsum[1] * n[0]);
  const HistoryStep h = advance_projected(xi_old, vtx, vty, vtz, dt, n);
  double x = h.x, y = h.y, z = h.z;
  const double trial2 = h.trial2;
  const double g = m_eff * t.gamma_t;
  r.Fx = -(t.k_t * x + g * vtx);
  r.Fy = -(t.k_t * y + g * vty);
  r.Fz = -(t.k_t * z + g * vtz);
  const double F = std::sqrt(r.Fx * r.Fx + r.Fy * r.Fy + r.Fz * r.Fz);
  const double limit = t.mu * std::abs(f_n);
  // Coulomb, written without branches so that a loop over contacts
  // vectorises (the cell list's): both outcomes are computed and the law's
  // one is selected, the arithmetic of each exactly the branchy form's
  //   sliding, trial2 != 0: scale = limit/F, xi cut back, F_t *= scale
  //   sliding, trial2 == 0: no displacement yet, only the dashpot over the
  //                         limit: scale = 0, F_t = 0, xi kept
  //   sticking:             scale = 1
  // (an unselected limit/F or g/k_t may be inf or NaN; it is never used).
  const bool sliding = F > limit;
  const bool displaced = trial2 != 0.0;
  const bool cut = sliding && displaced;
  r.sliding = sliding;
  r.near_limit = F > near_limit_share * limit;
  const double proj2 = x * x + y * y + z * z;
  const double q = limit / F, c = g / t.k_t;
  const double scale = sliding ? (cut ? q : 0.0) : 1.0;
  x = cut ? scale * (x + c * vtx) - c * vtx : x;
  y = cut ? scale * (y + c * vty) - c * vty : y;
  z = cut ? scale * (z + c * vtz) - c * vtz : z;
  r.Fx = sliding ? (cut ? r.Fx * scale : 0.0) : r.Fx;
  r.Fy = sliding ? (cut ? r.Fy * scale : 0.0) : r.Fy;
  r.Fz = sliding ? (cut ? r.Fz * scale : 0.0) : r.Fz;
  const double kept2 = x * x + y * y + z * z;
  r.E_slide = sliding ? 0.5 * t.k_t * (proj2 - kept2) : 0.0;
  r.xi[0] = x; r.xi[1] = y; r.xi[2] = z;
  r.U_t = 0.5 * t.k_t * kept2;
  r.P_t = scale * g * (vtx * vtx + vty * vty + vtz * vtz);
  return r;
}

}  // namespace granref::contact
