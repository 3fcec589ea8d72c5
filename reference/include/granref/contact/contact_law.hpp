#pragma once
// The contact law of granref: one composed law per combination of sub-models
// (core/contact_model.hpp has the slots), a type that owns its pair. It says
// what it needs of a pair, what it computes, how the result is shared between
// the two spheres and how it is summed; the engines only find the pairs, hand
// them to it and add its results in pair order (reference_engine.cpp, the
// cell list's serial, block and threaded loops), so no engine knows a law.
//
// A law Law<Sizes, Normal, power dashpot, Tangential, rolling> declares
//   history_width   doubles of history per contact: 0, 3 (the tangential
//                   xi) or 6 (xi and the rolling psi)
//   Inputs          its per-pair inputs: the normal dashpot's eta, with a
//                   tangential law the reduced mass m_eff, with per-particle
//                   sizes the radii R_i, R_j (contact_inputs() makes them)
//   Geometry        the pair's contact distance and contact test: d for equal
//                   spheres, R_i + R_j for per-particle sizes (a cohesive law
//                   would touch beyond it)
//   Result          its per-pair outputs: the force on j, the torques on i and
//                   on j, the energies and counts of each slot, the new
//                   histories (zero_result(): a pair with no force)
//   evaluate()      the law itself
//   on_i(), on_j()  the one sign rule: what a result adds to i's and to j's
//                   force and torque sums
//   accumulate()    the one sum of a result into the ForceSummary
//   keep()          its new histories, in pair order
//
// Composition: the normal sub-model (hooke or hertz, with the linear or the
// power dashpot), then the tangential one (none, or history when mu > 0; with
// hertz its k_t and gamma_t scaled by sqrt(delta/d)), then the rolling one
// (none, or sds). Conventions: n is the unit normal from i to j, delta > 0 the
// overlap, dv = v_j - v_i, v_n = dv . n (< 0 approaching); the force returned
// acts on j and -force on i (Newton's third law pair by pair). The tangential
// force acts at each sphere's contact point, R_i n from i's centre and -R_j n
// from j's: torques -R_i n x F_t on i and -R_j n x F_t on j (the same for
// equal spheres); the rolling torque acts on i and, opposite, on j.
#include <cstdint>
#include <type_traits>

#include "granref/contact/hertz.hpp"
#include "granref/contact/hertz_material.hpp"
#include "granref/contact/power_dashpot.hpp"
#include "granref/contact/rolling_sds.hpp"
#include "granref/contact/spring_dashpot.hpp"
#include "granref/contact/tangential_history.hpp"
#include "granref/contact/tangential_mindlin.hpp"
#include "granref/core/contact_history.hpp"
#include "granref/core/system.hpp"

namespace granref::contact {

// A pair's kinematics, as its engine found them.
struct PairKinematics {
  double n[3];
  double delta;
  double dv[3];
  double v_n;
};

// What a slot a law does not have contributes: nothing (distinct types, so
// that a Result may derive from several).
template <int>
struct Nothing {};

// Per-pair inputs, by slot.
struct NormalInputs { double eta; };          // the normal dashpot's coefficient
struct TangentialInputs { double m_eff; };    // reduced mass, for the tangential dashpot
struct SizeInputs { double R_i, R_j, R_eff; }; // per-particle sizes: the radii and R_i R_j / (R_i + R_j)
struct MaterialInputs {                      // hertz_material: the pair of materials' (4/3) E* and 8 G*, and
  double k_hertz, k_mindlin;                 // how the tangential force's lever arms shorten with delta:
  double lever_shift;                        // R - lever_shift delta (pair granular: 1/2 between spheres,
};                                           // 0 at a wall, as fix wall/gran granular)

// Per-pair outputs, by slot. Without friction only the normal part exists
// (zeroing ~20 unused doubles per contact cost the frictionless loop 80%).
struct NormalResult {
  double f[3];     // on j
  double U_n, P_n; // elastic energy, dissipation rate
};
struct TangentialResult_ {
  double torque[3];          // the tangential force's torque on i (on j too for equal spheres)
  double U_t, P_t, E_slide;
  bool sliding;
  bool near_limit;           // |F_t| > near_limit_share mu |f_n|
  double xi[3];              // the pair's history after this evaluation
};
struct TorqueOnJ { double torque_j[3]; };     // per-particle sizes: -R_j n x F_t, not i's
struct RollingResult_ {
  double torque_roll[3];     // on i (on j: the opposite)
  double roll[3];            // the rolling history after this evaluation
  double U_r, P_r, E_slide_r;
};

// The contact distance and test of equal spheres (d) and of spheres of their
// own radii (R_i + R_j). `touching(r2, i, j)`: r^2 below the pair's contact
// distance squared; `distance(i, j)`: that distance.
// (Written !(r2 >= ...): a NaN separation counts as touching, so that a
// non-finite state reaches the instability guard through its forces.)
struct EqualSpheres {
  double d, d2;
  bool touching(double r2, std::size_t, std::size_t) const { return !(r2 >= d2); }
  double distance(std::size_t, std::size_t) const { return d; }
};
struct OwnRadii {
  const double* radius;
  bool touching(double r2, std::size_t i, std::size_t j) const {
    const double s = radius[i] + radius[j];
    return !(r2 >= s * s);
  }
  double distance(std::size_t i, std::size_t j) const { return radius[i] + radius[j]; }
};

template <Sizes kSizes, Normal kNormal, bool kPowerDashpot, Tangential kTangential, bool kRolling>
struct Law {
  static constexpr Sizes sizes = kSizes;
  static constexpr Normal normal = kNormal;
  static constexpr bool power_dashpot = kPowerDashpot;
  static constexpr Tangential tangential = kTangential;
  static constexpr bool friction = kTangential != Tangential::none;
  static constexpr bool rolling = kRolling;
  static constexpr bool own_radii = kSizes == Sizes::per_particle;
  static constexpr bool material = kNormal == Normal::hertz_material;
  static constexpr int history_width = (friction ? 3 : 0) + (kRolling ? 3 : 0);
  static_assert(!kRolling || friction, "the rolling law needs the tangential history (spins)");
  static_assert(!material || own_radii, "hertz_material needs the particles' own radii (R* per pair)");
  static_assert((kTangential == Tangential::mindlin) <= material, "mindlin composes with hertz_material");

 private:
  static constexpr bool kFriction = friction;

 public:
  struct Inputs : NormalInputs,
                  std::conditional_t<kFriction || material, TangentialInputs, Nothing<1>>,
                  std::conditional_t<own_radii, SizeInputs, Nothing<2>>,
                  std::conditional_t<material, MaterialInputs, Nothing<6>> {};
  struct Result : NormalResult,
                  std::conditional_t<kFriction, TangentialResult_, Nothing<3>>,
                  std::conditional_t<kFriction && own_radii, TorqueOnJ, Nothing<4>>,
                  std::conditional_t<kRolling, RollingResult_, Nothing<5>> {};
  using Geometry = std::conditional_t<own_radii, OwnRadii, EqualSpheres>;

  static Geometry geometry(const ContactModel& m, const Particles& p) {
    if constexpr (own_radii) return OwnRadii{p.radius.data()};
    else { (void)p; return EqualSpheres{m.d, m.d * m.d}; }
  }
  // The pair's inputs: its constants (ContactModel::pair_constants, cached
  // per candidate by the cell list) and, with per-particle sizes, its radii.
  static Inputs inputs(const ContactModel& m, const PairConstants& c, const Particles& p, std::size_t i,
                       std::size_t j) {
    Inputs in;
    in.eta = c.eta;
    if constexpr (kFriction || material) in.m_eff = c.m_eff;
    if constexpr (own_radii) {
      in.R_i = p.radius[i];
      in.R_j = p.radius[j];
      in.R_eff = in.R_i * in.R_j / (in.R_i + in.R_j);
    } else {
      (void)p; (void)i; (void)j;
    }
    if constexpr (material) {
      const MaterialPair& mp = m.material_pair(p, i, j);
      in.k_hertz = mp.k_hertz;
      in.k_mindlin = mp.k_mindlin;
      in.lever_shift = 0.5;
    } else {
      (void)m;
    }
    return in;
  }

  // A grain of radius R_i against a flat wall (engine/walls.hpp): the wall's
  // radius and mass infinite, so m_eff is the grain's (c.m_eff), R_eff = R_i,
  // and the wall's side of the contact neither moves nor spins (R_j = 0 in
  // the surfaces' relative velocity). A law of equal spheres has no radii:
  // its states get their own sizes before they get walls (walls.hpp).
  static Inputs wall_inputs(const ContactModel& m, const PairConstants& c, double R_i, int material_i,
                            int material_wall) {
    Inputs in;
    in.eta = c.eta;
    if constexpr (kFriction || material) in.m_eff = c.m_eff;
    if constexpr (own_radii) { in.R_i = R_i; in.R_j = 0.0; in.R_eff = R_i; }
    else (void)R_i;
    if constexpr (material) {
      const MaterialPair& mp = m.material_pairs[std::size_t(material_i)][std::size_t(material_wall)];
      in.k_hertz = mp.k_hertz;
      in.k_mindlin = mp.k_mindlin;
      in.lever_shift = 0.0;
    } else {
      (void)m; (void)material_i; (void)material_wall;
    }
    return in;
  }

  // w_i, w_j: spins (with friction); old: the pair's histories (nullptrs: a
  // new contact); dt: the time over which they advance (0: observe only).
  static inline Result evaluate(const ContactModel& law, const PairKinematics& k, const Inputs& in, const double* w_i,
                                const double* w_j, const double* xi_old, const double* roll_old, double dt) {
    double s_hertz = 1.0, a_contact = 0.0, eta_at = 0.0;
    Evaluation e;
    if constexpr (material) {
      const HertzMaterialEvaluation h =
          hertz_material_tsuji(k.delta, k.v_n, in.k_hertz, in.R_eff, in.m_eff, law.tsuji_alpha, law.clamp);
      e = h.e;
      a_contact = h.a;
      eta_at = h.eta;
    } else if constexpr (kNormal == Normal::hertz) {
      // sqrt(delta/d) for equal spheres of diameter d; with their own radii
      // 2 sqrt(delta R_eff)/d, LAMMPS' sqrt(delta R_eff) in granref's unit
      // (hertz.hpp), i.e. sqrt(delta / (d^2 / (4 R_eff)))
      const double d_hertz = own_radii ? law.d * law.d / (4.0 * reduced_radius(in)) : law.d;
      const HertzEvaluation h = hertz_spring_dashpot(k.delta, k.v_n, law.k_n, in.eta, d_hertz, law.clamp);
      e = h.e;
      s_hertz = h.s;
    } else if constexpr (kPowerDashpot) {
      e = spring_power_dashpot(k.delta, k.v_n, law.k_n, in.eta, law.dashpot_exponent, law.v_ref, law.clamp);
    } else {
      e = spring_dashpot(k.delta, k.v_n, law.k_n, in.eta, law.clamp);
    }
    Result out;
    out.U_n = e.U;
    out.P_n = e.P;
    if constexpr (!kFriction) {
      out.f[0] = e.f_n * k.n[0]; out.f[1] = e.f_n * k.n[1]; out.f[2] = e.f_n * k.n[2];
      (void)w_i; (void)w_j; (void)xi_old; (void)roll_old; (void)dt; (void)s_hertz; (void)a_contact; (void)eta_at;
    } else {
      // R_i w_i + R_j w_j: for equal spheres R (w_i + w_j), R = d/2
      double wsum[3];
      if constexpr (own_radii) {
        for (int q = 0; q < 3; ++q) wsum[q] = in.R_i * w_i[q] + in.R_j * w_j[q];
      } else {
        const double R = 0.5 * law.d;
        for (int q = 0; q < 3; ++q) wsum[q] = R * (w_i[q] + w_j[q]);
      }
      TangentialResult t;
      if constexpr (kTangential == Tangential::mindlin) {  // k_t = 8 G* a, its dashpot a multiple of the normal one's
        const MindlinInputs mi{in.k_mindlin * a_contact, law.gamma_t_ratio * eta_at, law.tangential.mu};
        t = tangential_mindlin(mi, k.n, k.dv, k.v_n, wsum, e.f_n, xi_old, dt);
      } else {
        TangentialParams tp = law.tangential;
        if constexpr (kNormal == Normal::hertz) {  // Silbert's model H: k_t and gamma_t scale as the normal law
          tp.k_t *= s_hertz;
          tp.gamma_t *= s_hertz;
        }
        t = tangential_history(tp, k.n, k.dv, k.v_n, wsum, e.f_n, in.m_eff, xi_old, dt);
        (void)a_contact; (void)eta_at;
      }
      out.f[0] = e.f_n * k.n[0] + t.Fx; out.f[1] = e.f_n * k.n[1] + t.Fy; out.f[2] = e.f_n * k.n[2] + t.Fz;
      // -R n x F_t on each sphere, R its lever arm: its own radius (gran/*),
      // or with hertz_material pair granular's R - delta/2 (R at a wall)
      const double cx = k.n[1] * t.Fz - k.n[2] * t.Fy, cy = k.n[2] * t.Fx - k.n[0] * t.Fz, cz = k.n[0] * t.Fy - k.n[1] * t.Fx;
      double lever_i, lever_j = 0.0;
      if constexpr (material) {
        lever_i = in.R_i - in.lever_shift * k.delta;
        lever_j = in.R_j - in.lever_shift * k.delta;
      } else if constexpr (own_radii) {
        lever_i = in.R_i;
        lever_j = in.R_j;
      } else {
        lever_i = 0.5 * law.d;
      }
      out.torque[0] = -lever_i * cx;
      out.torque[1] = -lever_i * cy;
      out.torque[2] = -lever_i * cz;
      if constexpr (own_radii) {
        out.torque_j[0] = -lever_j * cx;
        out.torque_j[1] = -lever_j * cy;
        out.torque_j[2] = -lever_j * cz;
      } else {
        (void)lever_j;
      }
      out.U_t = t.U_t; out.P_t = t.P_t; out.E_slide = t.E_slide;
      out.xi[0] = t.xi[0]; out.xi[1] = t.xi[1]; out.xi[2] = t.xi[2];
      out.sliding = t.sliding;
      out.near_limit = t.near_limit;
      if constexpr (kRolling) {
        const double R_eff = own_radii ? reduced_radius(in) : law.R_eff();
        const RollingResult r = rolling_sds(law.roll, k.n, w_i, w_j, R_eff, e.f_n, roll_old, dt);
        for (int q = 0; q < 3; ++q) { out.torque_roll[q] = r.torque_i[q]; out.roll[q] = r.psi[q]; }
        out.U_r = r.U_r; out.P_r = r.P_r; out.E_slide_r = r.E_slide;
      } else {
        (void)roll_old;
      }
    }
    return out;
  }

  // A pair with no force (coincident centres, or out of contact in the
  // threaded path's buffers): every field zero, adding nothing to any sum.
  static Result zero_result() {
    Result z{};
    return z;
  }

  // The sign rule, once for every loop: j gets +f and i gets -f; with
  // friction each gets its tangential torque, with rolling i gets +torque_roll
  // and j -torque_roll. F and T are one particle's force and torque sums:
  // Sum::pack(x, y, z) makes a 3-vector of the sum's kind (a 4-wide register,
  // say), add() and sub() apply one. Each sum receives its terms in this
  // order, whatever the loop: the bits are the same in all. on_pair() is both,
  // j's terms then i's.
  template <class Sum>
  static inline void on_i(const Result& r, Sum&& F, Sum&& T) {
    using S = std::decay_t<Sum>;
    F.sub(S::pack(r.f[0], r.f[1], r.f[2]));
    if constexpr (kFriction) T.add(S::pack(r.torque[0], r.torque[1], r.torque[2]));
    if constexpr (kRolling) T.add(S::pack(r.torque_roll[0], r.torque_roll[1], r.torque_roll[2]));
    if constexpr (!kFriction) (void)T;
  }
  template <class Sum>
  static inline void on_j(const Result& r, Sum&& F, Sum&& T) {
    using S = std::decay_t<Sum>;
    F.add(S::pack(r.f[0], r.f[1], r.f[2]));
    if constexpr (kFriction) T.add(S::pack(torque_on_j(r)[0], torque_on_j(r)[1], torque_on_j(r)[2]));
    if constexpr (kRolling) T.sub(S::pack(r.torque_roll[0], r.torque_roll[1], r.torque_roll[2]));
    if constexpr (!kFriction) (void)T;
  }
  template <class Sum>
  static inline void on_pair(const Result& r, Sum&& F_i, Sum&& F_j, Sum&& T_i, Sum&& T_j) {
    on_j(r, F_j, T_j);
    on_i(r, F_i, T_i);
  }

  // The one sum of a pair's result into the force summary (the geometry's
  // n_contacts and max_overlap are the engine's, who finds the contacts).
  static inline void accumulate(const Result& r, ForceSummary& sum) {
    sum.U_elastic += r.U_n;
    sum.P_dissipation += r.P_n;
    if constexpr (kFriction) {
      sum.U_tangential += r.U_t;
      sum.P_tangential += r.P_t;
      sum.E_slide += r.E_slide;
      sum.n_sliding += r.sliding;
      sum.n_near_limit += r.near_limit;
    }
    if constexpr (kRolling) {
      sum.U_rolling += r.U_r;
      sum.P_rolling += r.P_r;
      sum.E_slide_rolling += r.E_slide_r;
    }
  }

  // The pair's new histories (with friction; a frictionless law keeps none).
  template <class Writer>
  static inline void keep(const Result& r, std::uint64_t key, Writer& next) {
    if constexpr (kRolling) next.add(key, r.xi, r.roll);
    else if constexpr (kFriction) next.add(key, r.xi);
    else { (void)r; (void)key; (void)next; }
  }

 private:
  static const double* torque_on_j(const Result& r) {
    if constexpr (kFriction && own_radii) return r.torque_j;
    else if constexpr (kFriction) return r.torque;
    else { (void)r; return nullptr; }
  }
  static double reduced_radius(const Inputs& in) {
    if constexpr (own_radii) return in.R_eff;
    else { (void)in; return 0.0; }
  }
};

// A history appended with push_back (the reference engine's, the threaded
// path's), with HistoryWriter's add().
struct HistoryAppender {
  ContactHistory& h;
  void add(std::uint64_t key, const double xi[3]) { h.push_back(key, xi[0], xi[1], xi[2]); }
  void add(std::uint64_t key, const double xi[3], const double roll[3]) { h.push_back(key, xi, roll); }
};

}  // namespace granref::contact
