#pragma once
// A block of up to kBlock contacts of one law (contact_law.hpp) as
// structures of arrays, the layout the cell list's serial loop evaluates them
// in: (1) each contact's separation, relative velocity, inputs, spins and
// histories set in pair order (set()); (2) the law over the block, one
// independent evaluation per contact, a loop the compiler vectorises
// (evaluate(), branch-free because the law is); (3) each contact's result read
// back in pair order (result()) for the law's sign rule, sum and histories.
// A law's block holds the arrays of its slots only: a frictionless one has no
// spins, torques or histories, so its gather and evaluation carry none.
//
// The kinematics are the cell list's: n = (dx, dy, dz) * (1/r), delta = the
// pair's contact distance - r (the reference engine divides by r: the two
// engines differ by round-off, which their differential tests rely on).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "granref/contact/contact_law.hpp"

namespace granref::contact {

inline constexpr std::size_t kBlock = 64;
using Vec3 = std::array<double, 3>;

// The cell list's kinematics of a pair at separation (dx, dy, dz), r > 0 its
// length, at contact distance `distance`, with relative velocity dv: the same
// arithmetic in its block loop and its threaded one (their bits are equal).
inline __attribute__((always_inline)) PairKinematics separation_kinematics(double dx, double dy, double dz, double r,
                                                                           double distance, const double dv[3]) {
  const double inv_r = 1.0 / r;
  PairKinematics k;
  k.n[0] = dx * inv_r; k.n[1] = dy * inv_r; k.n[2] = dz * inv_r;
  k.delta = distance - r;
  k.dv[0] = dv[0]; k.dv[1] = dv[1]; k.dv[2] = dv[2];
  k.v_n = k.dv[0] * k.n[0] + k.dv[1] * k.n[1] + k.dv[2] * k.n[2];
  return k;
}

// Each slot's arrays. Results stored as doubles throughout (the flags as 1.0
// or 0.0), so that the vectorised loop can store them.
struct NormalLanes {
  double eta[kBlock];
  double f[3][kBlock], delta[kBlock], U_n[kBlock], P_n[kBlock];
};
struct MassLanes {
  double m_eff[kBlock];
};
struct MaterialLanes {
  double k_hertz[kBlock], k_mindlin[kBlock], lever_shift[kBlock];
};
struct TangentialLanes {
  double w_i[3][kBlock], w_j[3][kBlock], xi0[3][kBlock];
  double torque[3][kBlock], xi[3][kBlock];
  double U_t[kBlock], P_t[kBlock], E_slide[kBlock], sliding[kBlock], near_limit[kBlock];
};
struct SizeLanes {
  double distance[kBlock], R_i[kBlock], R_j[kBlock], R_eff[kBlock];
};
struct TorqueOnJLanes {
  double torque_j[3][kBlock];
};
struct RollingLanes {
  double roll0[3][kBlock];
  double torque_roll[3][kBlock], roll[3][kBlock], U_r[kBlock], P_r[kBlock], E_slide_r[kBlock];
};

template <class L>
struct LawBlock : NormalLanes,
                  std::conditional_t<L::friction || L::material, MassLanes, Nothing<14>>,
                  std::conditional_t<L::material, MaterialLanes, Nothing<15>>,
                  std::conditional_t<L::friction, TangentialLanes, Nothing<10>>,
                  std::conditional_t<L::own_radii, SizeLanes, Nothing<11>>,
                  std::conditional_t<L::friction && L::own_radii, TorqueOnJLanes, Nothing<12>>,
                  std::conditional_t<L::rolling, RollingLanes, Nothing<13>> {
  using Inputs = typename L::Inputs;
  using Result = typename L::Result;
  std::int32_t i[kBlock], j[kBlock];
  double dx[kBlock], dy[kBlock], dz[kBlock], r2[kBlock];
  double dv[3][kBlock];

  // (1) Contact m: pair (pi, pj) at separation (sx, sy, sz), r^2 = sr2, at
  // contact distance `distance`, relative velocity dv_ = v_j - v_i, with its
  // inputs, the spheres' spins and the pair's histories (nullptrs: new).
  // (The vectors by value: no store into the block can alias them.)
  inline __attribute__((always_inline)) void set(std::size_t m, int pi, int pj, double sx, double sy, double sz,
                                                 double sr2, double distance, const Vec3 dv_, const Inputs in,
                                                 const Vec3 w_i_, const Vec3 w_j_, const HistoryEntry old) {
    i[m] = pi; j[m] = pj;
    dx[m] = sx; dy[m] = sy; dz[m] = sz; r2[m] = sr2;
    for (int q = 0; q < 3; ++q) dv[q][m] = dv_[q];
    this->eta[m] = in.eta;
    if constexpr (L::friction || L::material) this->m_eff[m] = in.m_eff;
    if constexpr (L::material) {
      this->k_hertz[m] = in.k_hertz; this->k_mindlin[m] = in.k_mindlin; this->lever_shift[m] = in.lever_shift;
    }
    if constexpr (L::friction) {
      for (int q = 0; q < 3; ++q) {
        this->w_i[q][m] = w_i_[q];
        this->w_j[q][m] = w_j_[q];
        this->xi0[q][m] = old.xi ? old.xi[q] : 0.0;  // 0.0 + v dt == v dt: a new contact
      }
    } else {
      (void)w_i_; (void)w_j_; (void)old;
    }
    if constexpr (L::rolling)
      for (int q = 0; q < 3; ++q) this->roll0[q][m] = old.roll ? old.roll[q] : 0.0;
    if constexpr (L::own_radii) {
      this->distance[m] = distance;
      this->R_i[m] = in.R_i; this->R_j[m] = in.R_j; this->R_eff[m] = in.R_eff;
    } else {
      (void)distance;
    }
  }

  // (2) The law of contacts [0, m): each independent of the others.
  inline __attribute__((always_inline)) void evaluate(const ContactModel& law_in, std::size_t m, double dt) {
    const ContactModel law = law_in;  // a local copy: the stores into the block cannot alias it
#if defined(__GNUC__) && !defined(__clang__)  // clang (the fuzz build) has no ivdep and warns
#pragma GCC ivdep
#endif
    for (std::size_t q = 0; q < m; ++q) {
      const double r = std::sqrt(r2[q]);
      const double dv_q[3] = {dv[0][q], dv[1][q], dv[2][q]};
      double dist;
      if constexpr (L::own_radii) dist = this->distance[q];
      else dist = law.d;
      const PairKinematics k = separation_kinematics(dx[q], dy[q], dz[q], r, dist, dv_q);
      Inputs in;
      in.eta = this->eta[q];
      const double *w_i_ = nullptr, *w_j_ = nullptr, *xi0_ = nullptr, *roll0_ = nullptr;
      double wi[3], wj[3], x0[3], p0[3];
      if constexpr (L::friction || L::material) in.m_eff = this->m_eff[q];
      if constexpr (L::material) {
        in.k_hertz = this->k_hertz[q]; in.k_mindlin = this->k_mindlin[q]; in.lever_shift = this->lever_shift[q];
      }
      if constexpr (L::friction) {
        for (int d = 0; d < 3; ++d) { wi[d] = this->w_i[d][q]; wj[d] = this->w_j[d][q]; x0[d] = this->xi0[d][q]; }
        w_i_ = wi; w_j_ = wj; xi0_ = x0;
      }
      if constexpr (L::rolling) {
        for (int d = 0; d < 3; ++d) p0[d] = this->roll0[d][q];
        roll0_ = p0;
      }
      if constexpr (L::own_radii) { in.R_i = this->R_i[q]; in.R_j = this->R_j[q]; in.R_eff = this->R_eff[q]; }
      const Result c = L::evaluate(law, k, in, w_i_, w_j_, xi0_, roll0_, dt);
      this->delta[q] = k.delta;
      for (int d = 0; d < 3; ++d) this->f[d][q] = c.f[d];
      this->U_n[q] = c.U_n; this->P_n[q] = c.P_n;
      if constexpr (L::friction) {
        for (int d = 0; d < 3; ++d) { this->torque[d][q] = c.torque[d]; this->xi[d][q] = c.xi[d]; }
        this->U_t[q] = c.U_t; this->P_t[q] = c.P_t; this->E_slide[q] = c.E_slide;
        this->sliding[q] = c.sliding ? 1.0 : 0.0;
        this->near_limit[q] = c.near_limit ? 1.0 : 0.0;
      }
      if constexpr (L::friction && L::own_radii)
        for (int d = 0; d < 3; ++d) this->torque_j[d][q] = c.torque_j[d];
      if constexpr (L::rolling) {
        for (int d = 0; d < 3; ++d) { this->torque_roll[d][q] = c.torque_roll[d]; this->roll[d][q] = c.roll[d]; }
        this->U_r[q] = c.U_r; this->P_r[q] = c.P_r; this->E_slide_r[q] = c.E_slide_r;
      }
    }
  }

  // (3) Contact q's result, as the law returned it.
  inline __attribute__((always_inline)) Result result(std::size_t q) const {
    Result c;
    for (int d = 0; d < 3; ++d) c.f[d] = this->f[d][q];
    c.U_n = this->U_n[q]; c.P_n = this->P_n[q];
    if constexpr (L::friction) {
      for (int d = 0; d < 3; ++d) { c.torque[d] = this->torque[d][q]; c.xi[d] = this->xi[d][q]; }
      c.U_t = this->U_t[q]; c.P_t = this->P_t[q]; c.E_slide = this->E_slide[q];
      c.sliding = this->sliding[q] != 0.0;
      c.near_limit = this->near_limit[q] != 0.0;
    }
    if constexpr (L::friction && L::own_radii)
      for (int d = 0; d < 3; ++d) c.torque_j[d] = this->torque_j[d][q];
    if constexpr (L::rolling) {
      for (int d = 0; d < 3; ++d) { c.torque_roll[d] = this->torque_roll[d][q]; c.roll[d] = this->roll[d][q]; }
      c.U_r = this->U_r[q]; c.P_r = this->P_r[q]; c.E_slide_r = this->E_slide_r[q];
    }
    return c;
  }
};

}  // namespace granref::contact
