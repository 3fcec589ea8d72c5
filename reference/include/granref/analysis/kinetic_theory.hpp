#pragma once
// Haff's law for a homogeneous granular gas of smooth inelastic spheres
// (diameter d, mass m, constant normal restitution e) in three dimensions.
//
// Enskog's collision frequency per grain, omega_E = 4 sqrt(pi) n d^2 g(d)
// sqrt(T/m) (n the number density, g(d) the pair correlation at contact),
// and a Maxwellian velocity distribution: a collision with normal relative
// speed g_n removes (m/4)(1 - e^2) g_n^2, on average over collisions
// (1 - e^2) T, so with 3/2 n T the energy per volume,
//
//   dT/dt = -(1/3) (1 - e^2) omega_E T = -zeta0 T^(3/2),
//   zeta0 = (4/3) sqrt(pi) (1 - e^2) n d^2 g(d) / sqrt(m),
//
// solved by T(t) = T0 / (1 + t/t0)^2 with t0 = 2 / (zeta0 sqrt(T0)).
// g(d): Carnahan-Starling, (1 - phi/2) / (1 - phi)^3. T = m <v_x^2> per
// component, energy units. Left out: the velocity distribution's departure
// from a Maxwellian in the cooling state (first Sonine coefficient a2,
// van Noije & Ernst 1998, multiplies zeta0 by 1 + 3 a2 / 16: 0.997 at
// e = 0.88), velocity correlations between collision partners, and the soft
// spheres' finite contact time.
#include <cmath>

namespace granref::kinetic {

inline double carnahan_starling_g(double phi) { return (1.0 - 0.5 * phi) / std::pow(1.0 - phi, 3); }

inline double number_density(double phi, double d) { return phi / (M_PI / 6.0 * d * d * d); }

// Enskog's collision frequency per grain at temperature T.
inline double enskog_frequency(double phi, double d, double m, double T) {
  return 4.0 * std::sqrt(M_PI) * number_density(phi, d) * d * d * carnahan_starling_g(phi) * std::sqrt(T / m);
}

// zeta0 sqrt(T) = (1/3)(1 - e^2) omega_E(T).
inline double haff_zeta0(double phi, double e, double d, double m) {
  return (1.0 - e * e) / 3.0 * enskog_frequency(phi, d, m, 1.0);
}

inline double haff_t0(double phi, double e, double d, double m, double T0) {
  return 2.0 / (haff_zeta0(phi, e, d, m) * std::sqrt(T0));
}

inline double haff_temperature(double t, double T0, double t0) { return T0 / ((1.0 + t / t0) * (1.0 + t / t0)); }

// The first Sonine coefficient of the homogeneous cooling state in 3D
// (van Noije & Ernst 1998): a2 = 16 (1 - e)(1 - 2 e^2) / (81 - 17 e + 30 e^2 (1 - e)).
inline double sonine_a2(double e) {
  return 16.0 * (1.0 - e) * (1.0 - 2.0 * e * e) / (81.0 - 17.0 * e + 30.0 * e * e * (1.0 - e));
}

}  // namespace granref::kinetic
