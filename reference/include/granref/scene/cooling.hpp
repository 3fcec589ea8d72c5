#pragma once
// The homogeneous cooling scene: a granular gas of N grains in a cubic box
// of side L, periodic in x, y and z, at solid fraction phi, no plates, no
// drive. Positions by random sequential addition (no overlaps), velocities
// Gaussian with temperature T0 per component (T = m <|v - v_cm|^2> / 3,
// energy units), total momentum exactly zero and the temperature exactly T0,
// no spin. The law is granref's frictionless spring-dashpot with
// restitution e (constant: the gas cools by Haff's law,
// analysis/kinetic_theory.hpp).
#include <cstdint>

#include "granref/core/system.hpp"
#include "granref/scene/scene.hpp"

namespace granref {

struct CoolingSpec {
  static constexpr SceneKind kind = SceneKind::cooling;
  int N = 2000;
  double phi = 0.1;     // solid fraction N (pi/6) d^3 / L^3
  double T0 = 0.04;     // initial granular temperature (v_rms per component 0.2 for m = 1)
  double k_n = 1000.0, e = 0.88, m = 1.0, d = 1.0;
  std::uint64_t seed = 1;
};

// Throws std::invalid_argument for N < 2, phi outside (0, 0.3] (random
// sequential addition jams near 0.38) or T0 <= 0.
System build(const CoolingSpec& spec);
inline System cooling_gas(const CoolingSpec& spec) { return make_scene(spec); }

// Granular temperature m <|v - v_cm|^2> / 3 of the grains.
double granular_temperature(const System& s);

// The kinetic energy of the coarse-grained flow over the total (about the
// centre of mass), the grains binned in n^3 equal cells of the periodic box:
// sum over cells of |sum of v in the cell|^2 / (cell count) over sum of |v|^2.
// For independent velocities its expectation is about n^3 / N (each cell's
// mean carries one grain's share of the energy); a shear or clustering
// instability makes it grow toward 1.
double flow_energy_fraction(const System& s, int n);

// The cell counts' variance over their mean, the grains binned in n^3 equal
// cells: 1 for independent (Poisson) positions, below 1 for hard spheres at a
// finite density, above when the gas clusters.
double count_variance_ratio(const System& s, int n);

}  // namespace granref
