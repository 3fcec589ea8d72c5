#pragma once
// The contact law of granref: the one function that turns a pair in contact
// into forces, torques, energies and its new histories. Both engines call it
// (the threaded and the vectorised cell-list paths too); an engine decides
// which pairs touch and how it finds their separation, never what the law
// computes.
//
// Composition (core/contact_model.hpp has the slots): the normal sub-model
// (hooke or hertz, with the linear or the power dashpot, eta per body pair),
// then the tangential one (none, or history when mu > 0; with hertz its k_t
// and gamma_t scaled by sqrt(delta/d)), then the rolling one (none, or sds).
// The Law type (contact/dispatch.hpp) selects them at compile time, so the
// force loops carry no per-pair branch on them.
//
// Conventions: n is the unit normal from i to j, delta = d - r > 0 the
// overlap, dv = v_j - v_i, v_n = dv . n (< 0 approaching). The force returned
// acts on j; -force acts on i (Newton's third law holds pair by pair). The
// tangential force's torque is the same on both spheres (equal radii); the
// rolling torque acts on i and, with the opposite sign, on j.
#include "granref/contact/dispatch.hpp"
#include "granref/contact/hertz.hpp"
#include "granref/contact/power_dashpot.hpp"
#include "granref/contact/rolling_sds.hpp"
#include "granref/contact/spring_dashpot.hpp"
#include "granref/contact/tangential_history.hpp"

namespace granref::contact {

struct PairKinematics {
  double n[3];
  double delta;
  double dv[3];
  double v_n;
};

// Without friction only f, U_n and P_n are set (the rest is left unwritten:
// zeroing ~20 unused doubles per contact cost the frictionless loop 80%);
// without rolling the rolling fields likewise.
struct PairForce {
  double f[3];                       // on j
  double U_n, P_n;                   // normal: elastic energy, dissipation rate
  double torque[3];                  // with friction only: the tangential force's, on each sphere
  double U_t, P_t, E_slide;          // with friction only
  double xi[3];                      // with friction only: the pair's history after this evaluation
  bool sliding;                      // with friction only
  bool near_limit;                   // with friction only: |F_t| > near_limit_share mu |f_n|
  double torque_roll[3];             // with rolling only: on i (on j: the opposite)
  double roll[3];                    // with rolling only: the rolling history after this evaluation
  double U_r, P_r, E_slide_r;        // with rolling only
};
// The result of a pair with no force (coincident centres): every field zero.
inline PairForce zero_pair_force() {
  PairForce z{};
  return z;
}

// w_i, w_j: angular velocities; xi_old, roll_old: the pair's histories
// (nullptr: new contact); dt: time over which the histories advance (0: observe only).
template <class L>
inline PairForce pair_force(const ContactModel& law, const PairKinematics& k, double eta, double m_eff,
                            const double* w_i, const double* w_j, const double* xi_old, const double* roll_old,
                            double dt) {
  double s_hertz = 1.0;
  Evaluation e;
  if constexpr (L::normal == Normal::hertz) {
    const HertzEvaluation h = hertz_spring_dashpot(k.delta, k.v_n, law.k_n, eta, law.d, law.clamp);
    e = h.e;
    s_hertz = h.s;
  } else if constexpr (L::power_dashpot) {
    e = spring_power_dashpot(k.delta, k.v_n, law.k_n, eta, law.dashpot_exponent, law.v_ref, law.clamp);
  } else {
    e = spring_dashpot(k.delta, k.v_n, law.k_n, eta, law.clamp);
  }
  PairForce out;
  out.U_n = e.U;
  out.P_n = e.P;
  if constexpr (!L::friction) {
    out.f[0] = e.f_n * k.n[0]; out.f[1] = e.f_n * k.n[1]; out.f[2] = e.f_n * k.n[2];
    (void)m_eff; (void)w_i; (void)w_j; (void)xi_old; (void)roll_old; (void)dt; (void)s_hertz;
  } else {
    const double R = 0.5 * law.d;  // every sphere has diameter d: R_i = R_j
    const double wsum[3] = {R * (w_i[0] + w_j[0]), R * (w_i[1] + w_j[1]), R * (w_i[2] + w_j[2])};
    TangentialParams tp = law.tangential;
    if constexpr (L::normal == Normal::hertz) {  // Silbert's model H: k_t and gamma_t scale as the normal law
      tp.k_t *= s_hertz;
      tp.gamma_t *= s_hertz;
    }
    const TangentialResult t = tangential_history(tp, k.n, k.dv, k.v_n, wsum, e.f_n, m_eff, xi_old, dt);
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
    if constexpr (L::rolling) {
      const RollingResult r = rolling_sds(law.roll, k.n, w_i, w_j, law.R_eff(), e.f_n, roll_old, dt);
      for (int q = 0; q < 3; ++q) { out.torque_roll[q] = r.torque_i[q]; out.roll[q] = r.psi[q]; }
      out.U_r = r.U_r; out.P_r = r.P_r; out.E_slide_r = r.E_slide;
    } else {
      (void)roll_old;
    }
  }
  return out;
}

}  // namespace granref::contact
