#pragma once
// The contact model of a scene: its sub-models composed (docs/model.md "Contact law"),
// with the per body-pair constants: whether the pair
// interacts, its reduced mass m_eff and its normal damping eta. Built once
// per scene from the parameters; System holds it and the engines take it
// from there.
//
//   normal       hooke: f_n = k_n delta - eta v_n (spring_dashpot.hpp), or the
//                toy model's power dashpot (power_dashpot.hpp)
//   damping      restitution: eta = 2 zeta(e) sqrt(m_eff k_n) per pair, so that
//                every pair rebounds with e (granref's default);
//                mass_velocity: eta = m_eff gamma_n with one gamma_n, the
//                grain-grain one (LAMMPS gran/hooke's convention: the same e for
//                grain-grain pairs, another for grain-plate pairs)
//   tangential   none (mu = 0) or history (mu > 0, tangential_history.hpp)
#include <array>
#include <stdexcept>
#include <string>

#include "granref/contact/power_dashpot.hpp"
#include "granref/contact/spring_dashpot.hpp"
#include "granref/contact/tangential_history.hpp"
#include "granref/core/particles.hpp"

namespace granref::contact {

enum class Damping { restitution, mass_velocity };
inline Damping parse_damping(const std::string& name) {
  if (name == "restitution") return Damping::restitution;
  if (name == "mass_velocity") return Damping::mass_velocity;
  throw std::invalid_argument("unknown damping '" + name + "' (accepted: restitution, mass_velocity)");
}

struct ContactTable {
  double d = 1.0;        // contact distance (all spheres have diameter d)
  double k_n = 1000.0;
  bool clamp = false;
  // Dashpot sub-model: 0 is the linear dashpot (the paper's); > 0 makes eta
  // speed-dependent, eta (|v_n|/v_ref)^dashpot_exponent (power_dashpot.hpp;
  // dashpot_exponent = 2 eps, toy model only).
  double dashpot_exponent = 0.0;
  double v_ref = 1.0;
  TangentialParams tangential;  // mu = 0: no friction
  std::array<std::array<double, n_body_kinds>, n_body_kinds> eta{};
  std::array<std::array<double, n_body_kinds>, n_body_kinds> m_eff{};
  std::array<std::array<bool, n_body_kinds>, n_body_kinds> interacts{};

  double eta_of(Body a, Body b) const { return eta[int(a)][int(b)]; }
  double m_eff_of(Body a, Body b) const { return m_eff[int(a)][int(b)]; }
  bool interacts_of(Body a, Body b) const { return interacts[int(a)][int(b)]; }
  bool friction() const { return tangential.mu > 0.0; }
  // The grain-grain pair: the one whose contact time and restitution a run is tuned for.
  double eta_grain_grain() const { return eta_of(Body::grain, Body::grain); }
  double m_eff_grain_grain() const { return m_eff_of(Body::grain, Body::grain); }
  // The law these constants parametrise is contact::pair_force (contact_law.hpp).

  // inv_mass[k]: inverse mass of a particle of body kind k (0: immovable).
  static ContactTable make(double d, double k_n, double e, bool clamp,
                           const std::array<double, n_body_kinds>& inv_mass,
                           Damping damping = Damping::restitution) {
    ContactTable t;
    t.d = d; t.k_n = k_n; t.clamp = clamp;
    const double m_gg = reduced_mass(inv_mass[0], inv_mass[0]);
    const double gamma_n = eta_for(e, m_gg, k_n) / m_gg;
    for (int a = 0; a < n_body_kinds; ++a)
      for (int b = 0; b < n_body_kinds; ++b) {
        const bool on = bodies_interact(Body(a), Body(b)) && (inv_mass[a] + inv_mass[b]) > 0.0;
        t.interacts[a][b] = on;
        t.m_eff[a][b] = on ? reduced_mass(inv_mass[a], inv_mass[b]) : 0.0;
        t.eta[a][b] = !on ? 0.0 : damping == Damping::restitution ? eta_for(e, t.m_eff[a][b], k_n)
                                                                   : t.m_eff[a][b] * gamma_n;
      }
    return t;
  }
  // Adds the tangential sub-model `history` (mu > 0) with k_t = kt_over_kn k_n.
  ContactTable& with_friction(double mu, double kt_over_kn, double gamma_t) {
    tangential = TangentialParams{mu, kt_over_kn * k_n, gamma_t};
    return *this;
  }
};

}  // namespace granref::contact
