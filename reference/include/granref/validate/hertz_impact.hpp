#pragma once
// The restitution of one head-on collision with Silbert's model H
// (contact/hertz.hpp) in continuous time: the expected value of the validate
// case hertz_normal_impact and of the tests of the law.
//
//   m_eff delta'' = -sqrt(delta/d) (k_n delta + eta delta'),   delta(0) = 0, delta'(0) = v > 0,
//
// integrated until delta returns to 0; e = -delta'(end) / v. Unclamped: the
// dashpot may pull at the end of the contact, as the law without its clamp
// does (contact.clamp = false, the default). Units and signs as hertz.hpp:
// k_n in k_m/d, eta in sqrt(m k_m), v the impact speed (> 0).
namespace granref::validation {

// RK4 (Boost.Odeint) at 2e5 steps per undamped contact time; the end found by
// linear interpolation between the two steps around delta = 0. The force's
// square-root onset at both ends (not smooth there, so RK4 is not fourth
// order) bounds its error in e by about 2 sqrt(v h / d) eta h / m_eff, 1e-8 at
// the paper's constants, far below the tolerances it is used with. Throws
// std::invalid_argument for a non-positive k_n, m_eff, d or v, or eta < 0.
double hertz_restitution(double k_n, double eta, double m_eff, double d, double v);

}  // namespace granref::validation
