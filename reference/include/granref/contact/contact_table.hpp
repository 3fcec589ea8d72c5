#pragma once
// Per body-pair constants of the contact law: whether the pair interacts, its
// reduced mass m_eff and its damping eta(e, m_eff, k_n). Built once per
// scene; engines index it by the two particles' Body.
#include <array>

#include "granref/contact/power_dashpot.hpp"
#include "granref/contact/spring_dashpot.hpp"
#include "granref/core/particles.hpp"

namespace granref::contact {

struct ContactTable {
  double d = 1.0;        // contact distance (all spheres have diameter d)
  double k_n = 1000.0;
  bool clamp = false;
  // Dashpot sub-model: 0 is the linear dashpot (the paper's); > 0 makes eta
  // speed-dependent, eta (|v_n|/v_ref)^dashpot_exponent (power_dashpot.hpp;
  // dashpot_exponent = 2 eps, toy model only).
  double dashpot_exponent = 0.0;
  double v_ref = 1.0;
  std::array<std::array<double, n_body_kinds>, n_body_kinds> eta{};
  std::array<std::array<double, n_body_kinds>, n_body_kinds> m_eff{};
  std::array<std::array<bool, n_body_kinds>, n_body_kinds> interacts{};

  double eta_of(Body a, Body b) const { return eta[int(a)][int(b)]; }
  bool interacts_of(Body a, Body b) const { return interacts[int(a)][int(b)]; }
  // The contact law this table composes: spring + the chosen dashpot.
  Evaluation evaluate(double delta, double v_n, double eta_pair) const {
    return dashpot_exponent == 0.0 ? spring_dashpot(delta, v_n, k_n, eta_pair, clamp)
                                   : spring_power_dashpot(delta, v_n, k_n, eta_pair, dashpot_exponent, v_ref, clamp);
  }

  // inv_mass[k]: inverse mass of a particle of body kind k (0: immovable).
  static ContactTable make(double d, double k_n, double e, bool clamp,
                           const std::array<double, n_body_kinds>& inv_mass) {
    ContactTable t;
    t.d = d; t.k_n = k_n; t.clamp = clamp;
    for (int a = 0; a < n_body_kinds; ++a)
      for (int b = 0; b < n_body_kinds; ++b) {
        const bool on = bodies_interact(Body(a), Body(b)) && (inv_mass[a] + inv_mass[b]) > 0.0;
        t.interacts[a][b] = on;
        t.m_eff[a][b] = on ? reduced_mass(inv_mass[a], inv_mass[b]) : 0.0;
        t.eta[a][b] = on ? eta_for(e, t.m_eff[a][b], k_n) : 0.0;
      }
    return t;
  }
};

}  // namespace granref::contact
