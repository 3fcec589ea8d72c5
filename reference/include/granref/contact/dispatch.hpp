#pragma once
// The one dispatch of granref's contact law: a contact model's combination of
// sub-models (core/contact_model.hpp) as a type, and the model built from its
// parameters. Every force loop of both engines (serial, threaded, the
// vectorised block path) is a template on that type, so that no loop branches
// on a sub-model per pair. Adding a sub-model means its evaluator (a header
// here), a Law parameter and a case of dispatch(), and its tests.
#include <array>

#include "granref/contact/contact_law.hpp"
#include "granref/contact/spring_dashpot.hpp"
#include "granref/core/contact_model.hpp"

namespace granref::contact {

// Calls f(Law<...>{}) with the model's combination of sub-models
// (contact_law.hpp): the one dispatch of granref, used by both engines'
// serial, threaded and vectorised loops, so that no loop branches on a
// sub-model per pair. Adding a sub-model means its evaluator, a Law
// parameter and a case here, and its tests.
template <class F>
decltype(auto) dispatch(const ContactModel& m, F&& f) {
  m.check();
  constexpr Tangential none = Tangential::none, history = Tangential::history, mindlin = Tangential::mindlin;
  const bool power = m.damping == Damping::power;
  if (m.sizes == Sizes::per_particle) {  // the power dashpot is the toy model's, of equal spheres (check())
    constexpr Sizes S = Sizes::per_particle;
    if (m.normal == Normal::hertz_material) {
      if (!m.friction()) return f(Law<S, Normal::hertz_material, false, none, false>{});
      if (!m.rolling_on()) return f(Law<S, Normal::hertz_material, false, mindlin, false>{});
      return f(Law<S, Normal::hertz_material, false, mindlin, true>{});
    }
    if (m.normal == Normal::hertz) {
      if (!m.friction()) return f(Law<S, Normal::hertz, false, none, false>{});
      if (!m.rolling_on()) return f(Law<S, Normal::hertz, false, history, false>{});
      return f(Law<S, Normal::hertz, false, history, true>{});
    }
    if (!m.friction()) return f(Law<S, Normal::hooke, false, none, false>{});
    if (!m.rolling_on()) return f(Law<S, Normal::hooke, false, history, false>{});
    return f(Law<S, Normal::hooke, false, history, true>{});
  }
  constexpr Sizes U = Sizes::uniform;
  if (m.normal == Normal::hertz) {
    if (!m.friction()) return f(Law<U, Normal::hertz, false, none, false>{});
    if (!m.rolling_on()) return f(Law<U, Normal::hertz, false, history, false>{});
    return f(Law<U, Normal::hertz, false, history, true>{});
  }
  if (!m.friction()) return power ? f(Law<U, Normal::hooke, true, none, false>{}) : f(Law<U, Normal::hooke, false, none, false>{});
  if (!m.rolling_on()) return power ? f(Law<U, Normal::hooke, true, history, false>{}) : f(Law<U, Normal::hooke, false, history, false>{});
  return power ? f(Law<U, Normal::hooke, true, history, true>{}) : f(Law<U, Normal::hooke, false, history, true>{});
}


// The model of a scene's bodies: inv_mass[k] is the inverse mass of a particle
// of body kind k (0: immovable); eta per pair from e (restitution: each pair's
// own; mass_velocity: the grain-grain gamma_n for all, or the given one).
// gamma_n_given > 0 (mass_velocity only): that gamma_n instead of the
// grain-grain one of e.
inline ContactModel make_model(double d, double k_n, double e, bool clamp, const std::array<double, n_body_kinds>& inv_mass,
                               Damping damping = Damping::restitution, double gamma_n_given = 0.0) {
  ContactModel t;
  t.d = d; t.k_n = k_n; t.clamp = clamp; t.damping = damping;
  const double m_gg = reduced_mass(inv_mass[0], inv_mass[0]);
  const double gamma_n = gamma_n_given > 0.0 ? gamma_n_given : eta_for(e, m_gg, k_n) / m_gg;
  t.inv_mass_kind = inv_mass;  // the rules of the tables below, for per-particle masses (ContactModel::pair_constants)
  t.zeta = damping_ratio(e);
  t.gamma_n = gamma_n;
  for (int a = 0; a < n_body_kinds; ++a)
    for (int b = 0; b < n_body_kinds; ++b) {
      const bool on = bodies_interact(Body(a), Body(b)) && (inv_mass[a] + inv_mass[b]) > 0.0;
      t.interacts[a][b] = on;
      t.m_eff[a][b] = on ? reduced_mass(inv_mass[a], inv_mass[b]) : 0.0;
      t.eta[a][b] = !on ? 0.0 : damping == Damping::mass_velocity ? t.m_eff[a][b] * gamma_n
                                                                  : eta_for(e, t.m_eff[a][b], k_n);
    }
  return t;
}

}  // namespace granref::contact
