#pragma once
// The contact law of granref: the one function that turns a pair in contact
// into forces, torques, energies and its new history. Both engines call it
// (the threaded cell-list path too); an engine decides which pairs touch and
// how it finds their separation, never what the law computes.
//
// Composition (contact_table.hpp): the normal sub-model (spring + linear or
// power dashpot, eta per body pair) and the tangential sub-model (none, or
// history when mu > 0). The two template flags select the sub-models at
// compile time, so the force loops carry no per-pair branch on them.
//
// Conventions: n is the unit normal from i to j, delta = d - r > 0 the
// overlap, dv = v_j - v_i, v_n = dv . n (< 0 approaching). The force returned
// acts on j; -force acts on i (Newton's third law holds pair by pair; the
// torques do not sum to zero, the tangential force's moment about the
// centres does: tau_i + tau_j + (x_j - x_i) x F = 0 for equal radii).
#include "granref/contact/contact_table.hpp"

namespace granref::contact {

struct PairKinematics {
  double n[3];
  double delta;
  double dv[3];
  double v_n;
};

// Without friction only f, U_n and P_n are set (the rest is left unwritten:
// zeroing ~20 unused doubles per contact cost the frictionless loop 80%).
struct PairForce {
  double f[3];                       // on j
  double U_n, P_n;                   // normal: elastic energy, dissipation rate
  double torque[3];                  // with friction only: on each sphere (equal radii: the same on i and j)
  double U_t, P_t, E_slide;          // with friction only
  double xi[3];                      // with friction only: the pair's history after this evaluation
  bool sliding;                      // with friction only
  bool near_limit;                   // with friction only: |F_t| > near_limit_share mu |f_n|
};
// The result of a pair with no force (coincident centres): every field zero.
inline PairForce zero_pair_force() {
  PairForce z{};
  return z;
}

// w_i, w_j: angular velocities; xi_old: the pair's history (nullptr: new
// contact); dt: time over which the history advances (0: observe only).
template <bool kPowerDashpot, bool kFriction>
inline PairForce pair_force(const ContactTable& law, const PairKinematics& k, double eta, double m_eff,
                            const double* w_i, const double* w_j, const double* xi_old, double dt) {
  const Evaluation e = kPowerDashpot
                           ? spring_power_dashpot(k.delta, k.v_n, law.k_n, eta, law.dashpot_exponent, law.v_ref, law.clamp)
                           : spring_dashpot(k.delta, k.v_n, law.k_n, eta, law.clamp);
  PairForce out;
  out.U_n = e.U;
  out.P_n = e.P;
  if constexpr (!kFriction) {
    out.f[0] = e.f_n * k.n[0]; out.f[1] = e.f_n * k.n[1]; out.f[2] = e.f_n * k.n[2];
    (void)m_eff; (void)w_i; (void)w_j; (void)xi_old; (void)dt;
  } else {
    const double R = 0.5 * law.d;  // every sphere has diameter d: R_i = R_j
    const double wsum[3] = {R * (w_i[0] + w_j[0]), R * (w_i[1] + w_j[1]), R * (w_i[2] + w_j[2])};
    const TangentialResult t = tangential_history(law.tangential, k.n, k.dv, k.v_n, wsum, e.f_n, m_eff, xi_old, dt);
    out.f[0] = e.f_n * k.n[0] + t.Fx; out.f[1] = e.f_n * k.n[1] + t.Fy; out.f[2] = e.f_n * k.n[2] + t.Fz;
    // tau = -R n x F_t on both spheres
    const double cx = k.n[1] * t.Fz - k.n[2] * t.Fy, cy = k.n[2] * t.Fx - k.n[0] * t.Fz, cz = k.n[0] * t.Fy - k.n[1] * t.Fx;
    out.torque[0] = -R * cx;
    out.torque[1] = -R * cy;
    out.torque[2] = -R * cz;
    out.U_t = t.U_t; out.P_t = t.P_t; out.E_slide = t.E_slide;
    out.xi[0] = t.xi[0]; out.xi[1] = t.xi[1]; out.xi[2] = t.xi[2];
    out.sliding = t.sliding;
    out.near_limit = t.near_limit;
  }
  return out;
}

}  // namespace granref::contact
