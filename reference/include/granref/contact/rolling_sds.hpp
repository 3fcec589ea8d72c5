#pragma once
// The rolling sub-model `sds` (spring, dashpot, slider on the rolling
// displacement; LAMMPS `pair_style granular ... rolling sds`, after Luding
// 2008 and Wang et al. 2015), in granref's conventions (n the unit normal from
// i to j, as everywhere):
//
//   R_eff    R_i R_j / (R_i + R_j) = d/4 for equal spheres
//   v_r      rolling velocity: v_r = R_eff (w_j - w_i) x n
//   psi      rolling displacement, the contact's rolling history: created at
//            zero, erased when the contact opens; each step
//            psi <- psi + v_r dt, then projected on the tangent plane,
//            psi <- psi - (psi.n) n (as the tangential history is; pair
//            granular instead rotates psi onto the new plane keeping |psi|:
//            the two differ by O(|psi| theta^2) per step, theta the normal's turn)
//   F_r      F_r = -k_r psi - gamma_r v_r  (a "rolling force", in force units)
//   slider   if |F_r| > mu_r |f_n|: F_r <- F_r mu_r |f_n| / |F_r| and psi is
//            reset so that the law gives that force,
//            psi <- -(mu_r |f_n| F_r/|F_r| + gamma_r v_r) / k_r  (pair granular's rule)
//   torques  on i: -R_eff n x F_r, on j: +R_eff n x F_r; they oppose the spheres'
//            relative rolling (with psi = 0 the torque on i is
//            gamma_r R_eff^2 ((w_j - w_i) less its part along n))
//   energies U_r = k_r |psi|^2 / 2 after the update; P_r = gamma_r |v_r|^2 (scaled
//            like F_r when sliding), the dashpot's dissipation rate; E_slide_r
//            = k_r (|psi_p|^2 - |psi|^2)/2, psi_p the projected trial: what the
//            slider removed in this evaluation
//
// Units: k_r in k_m/d (a force per rolling displacement), gamma_r in
// sqrt(m k_m) (absolute, as LAMMPS' gamma_roll), mu_r dimensionless: the
// largest rolling torque is mu_r R_eff |f_n|. Valid for theta << 1 per step.
// With k_r > 0 a sphere held below the slider's limit oscillates about its
// rest orientation; dt = 0 evaluates without advancing psi.
#include <cmath>

#include "granref/contact/history_step.hpp"
#include "granref/core/contact_model.hpp"

namespace granref::contact {

struct RollingResult {
  double F[3];        // the rolling force F_r
  double torque_i[3]; // -R_eff n x F_r (on j: the opposite)
  double psi[3];      // the history after this evaluation
  double U_r, P_r, E_slide;
};

// n: unit normal i -> j; w_i, w_j: spins; R_eff; f_n: the whole normal force;
// psi_old: the history (nullptr: a new contact).
inline RollingResult rolling_sds(const RollingParams& p, const double n[3], const double w_i[3], const double w_j[3],
                                 double R_eff, double f_n, const double* psi_old, double dt) {
  RollingResult r;
  const double rx = w_j[0] - w_i[0], ry = w_j[1] - w_i[1], rz = w_j[2] - w_i[2];
  const double vx = R_eff * (ry * n[2] - rz * n[1]);
  const double vy = R_eff * (rz * n[0] - rx * n[2]);
  const double vz = R_eff * (rx * n[1] - ry * n[0]);
  const HistoryStep h = advance_projected(psi_old, vx, vy, vz, dt, n);
  double x = h.x, y = h.y, z = h.z;
  const double trial2 = h.trial2;
  const double proj2 = x * x + y * y + z * z;
  double Fx = -(p.k_r * x + p.gamma_r * vx);
  double Fy = -(p.k_r * y + p.gamma_r * vy);
  double Fz = -(p.k_r * z + p.gamma_r * vz);
  const double F = std::sqrt(Fx * Fx + Fy * Fy + Fz * Fz);
  const double limit = p.mu_r * std::abs(f_n);
  // Without branches, as tangential_history.hpp: both outcomes computed, the law's selected.
  const bool sliding = F > limit, cut = sliding && trial2 != 0.0;
  const double q = limit / F;
  const double scale = sliding ? (cut ? q : 0.0) : 1.0;
  Fx *= scale; Fy *= scale; Fz *= scale;
  const double inv_k = 1.0 / p.k_r;
  x = cut ? -(Fx + p.gamma_r * vx) * inv_k : x;
  y = cut ? -(Fy + p.gamma_r * vy) * inv_k : y;
  z = cut ? -(Fz + p.gamma_r * vz) * inv_k : z;
  const double kept2 = x * x + y * y + z * z;
  r.F[0] = Fx; r.F[1] = Fy; r.F[2] = Fz;
  r.torque_i[0] = -R_eff * (n[1] * Fz - n[2] * Fy);
  r.torque_i[1] = -R_eff * (n[2] * Fx - n[0] * Fz);
  r.torque_i[2] = -R_eff * (n[0] * Fy - n[1] * Fx);
  r.psi[0] = x; r.psi[1] = y; r.psi[2] = z;
  r.U_r = 0.5 * p.k_r * kept2;
  r.P_r = scale * p.gamma_r * (vx * vx + vy * vy + vz * vz);
  r.E_slide = sliding ? 0.5 * p.k_r * (proj2 - kept2) : 0.0;
  return r;
}

}  // namespace granref::contact
