#pragma once
// The tangential sub-model `mindlin` (LAMMPS `pair_style granular ...
// tangential mindlin NULL x_gamma_t mu`, Mindlin 1949 without its partial
// slip's history of loading, as pair granular has it), with hertz_material:
//
//   k_t      8 G* a           a = sqrt(delta R*) (hertz_material.hpp), G* the pair's shear modulus
//   v_t      (v_j - v_i) - ((v_j - v_i).n) n - (R_i w_i + R_j w_j) x n   (as tangential_history.hpp)
//   xi       the shear displacement of j relative to i, the contact's history:
//            first turned onto the tangent plane of the current n keeping its
//            length (xi <- |xi| p/|p|, p = xi - (xi.n) n; pair granular's
//            rule, applied when |xi.n| k_t > 1e-10 mu |f_n|), then xi <- xi + v_t dt
//   F_t      -k_t xi - gamma_t v_t,  gamma_t = x_gamma_t eta (eta the normal
//            dashpot's coefficient at this overlap)                     on j; -F_t on i
//   Coulomb  if |F_t| > mu |f_n| (f_n the whole normal force): F_t <- F_t mu |f_n| / |F_t|
//            and xi <- -(mu |f_n| F_t/|F_t| + gamma_t v_t) / k_t (pair granular's
//            rule; with xi = 0 after the step, F_t <- 0)
//   energies U_t = k_t |xi|^2 / 2 (k_t of this overlap); P_t = gamma_t |v_t|^2
//            (scaled like F_t when sliding); E_slide = k_t (|xi_trial|^2 - |xi|^2) / 2
//
// This is the history rule of pair granular, not of gran/hooke/history
// (tangential_history.hpp projects after adding v_t dt and keeps no length):
// granref and LAMMPS then compute the same forces to round-off. With dt = 0
// (an observation) xi neither turns nor advances. Written without branches
// (both outcomes computed, the law's selected) for the vectorised loop.
#include <cmath>

#include "granref/contact/tangential_history.hpp"

namespace granref::contact {

// pair granular's threshold for turning the history onto the tangent plane.
inline constexpr double mindlin_turn_epsilon = 1e-10;

struct MindlinInputs {
  double k_t;      // 8 G* a
  double gamma_t;  // x_gamma_t eta
  double mu;
};

// n: unit normal i -> j; dv: v_j - v_i; wsum: R_i w_i + R_j w_j; f_n: the
// whole normal force; xi_old: the history (nullptr: a new contact).
inline TangentialResult tangential_mindlin(const MindlinInputs& t, const double n[3], const double dv[3], double v_n,
                                           const double wsum[3], double f_n, const double* xi_old, double dt) {
  TangentialResult r;
  const double vtx = dv[0] - v_n * n[0] - (wsum[1] * n[2] - wsum[2] * n[1]);
  const double vty = dv[1] - v_n * n[1] - (wsum[2] * n[0] - wsum[0] * n[2]);
  const double vtz = dv[2] - v_n * n[2] - (wsum[0] * n[1] - wsum[1] * n[0]);
  const double limit = t.mu * std::abs(f_n);
  double x = xi_old ? xi_old[0] : 0.0, y = xi_old ? xi_old[1] : 0.0, z = xi_old ? xi_old[2] : 0.0;
  // turned onto the tangent plane keeping its length (only when it advances)
  const double xn = x * n[0] + y * n[1] + z * n[2];
  const bool turn = dt > 0.0 && std::abs(xn) * t.k_t > mindlin_turn_epsilon * limit;
  const double length = std::sqrt(x * x + y * y + z * z);
  const double px = x - xn * n[0], py = y - xn * n[1], pz = z - xn * n[2];
  const double projected = std::sqrt(px * px + py * py + pz * pz);
  const double keep = projected > 0.0 ? length / projected : 0.0;
  x = turn ? px * keep : x;
  y = turn ? py * keep : y;
  z = turn ? pz * keep : z;
  x += vtx * dt;
  y += vty * dt;
  z += vtz * dt;
  const double trial2 = x * x + y * y + z * z;
  double Fx = -t.k_t * x - t.gamma_t * vtx;
  double Fy = -t.k_t * y - t.gamma_t * vty;
  double Fz = -t.k_t * z - t.gamma_t * vtz;
  const double F = std::sqrt(Fx * Fx + Fy * Fy + Fz * Fz);
  const bool sliding = F > limit;
  const bool displaced = trial2 != 0.0;
  const double q = limit / F;
  r.sliding = sliding;
  r.near_limit = F > near_limit_share * limit;
  const double inv_k = 1.0 / t.k_t;
  const bool cut = sliding && displaced;
  x = cut ? -(limit * Fx / F + t.gamma_t * vtx) * inv_k : x;
  y = cut ? -(limit * Fy / F + t.gamma_t * vty) * inv_k : y;
  z = cut ? -(limit * Fz / F + t.gamma_t * vtz) * inv_k : z;
  const double scale = sliding ? (cut ? q : 0.0) : 1.0;
  Fx = sliding ? (cut ? Fx * q : 0.0) : Fx;
  Fy = sliding ? (cut ? Fy * q : 0.0) : Fy;
  Fz = sliding ? (cut ? Fz * q : 0.0) : Fz;
  const double kept2 = x * x + y * y + z * z;
  r.Fx = Fx; r.Fy = Fy; r.Fz = Fz;
  r.xi[0] = x; r.xi[1] = y; r.xi[2] = z;
  r.U_t = 0.5 * t.k_t * kept2;
  r.P_t = scale * t.gamma_t * (vtx * vtx + vty * vty + vtz * vtz);
  r.E_slide = sliding ? 0.5 * t.k_t * (trial2 - kept2) : 0.0;
  return r;
}

}  // namespace granref::contact
