#pragma once
// The energy ledger (docs/design.md "Energy ledger"). Every term is an energy
// in k_m d^2; signs are such that, exactly, in continuous time
//
//   E_total = K_grains + K_rot + K_plate + U_elastic + U_t + U_spring + U_pressure + D - W_drive
//
// is constant: K_rot the grains' rotational kinetic energy, U_t the
// tangential springs' energy k_t |xi|^2 / 2, D (dissipated, >= 0) what the
// contacts took out (velocity_verlet.hpp: their work by the trapezoid, less
// their elastic energy's gain), W_drive what the moving spring end put in,
// U_pressure = p Lx Ly Z_top the potential of the constant pressure force.
// residual = E_total - E0, E0 being E_total at the last reset; with velocity
// Verlet it is the telescoping dt^2 sum |F|^2/(8m) of the scheme, O(dt^2).
// D_n, D_t, D_slide split D by mechanism (normal dashpot, tangential dashpot,
// Coulomb sliding), each from its own rate, at first order in dt; their sum
// tends to D as dt -> 0.
#include "granref/core/system.hpp"

namespace granref {

// With a rolling model U_r (its springs' k_r |psi|^2 / 2) joins U_t in
// E_total, and D_r (its dashpot and slider) is a fourth part of D. With
// gravity U_gravity = -sum m g . x joins it too, and with walls their
// contacts' energies and dissipation are the contacts' (U_elastic, D, ...).
// The residual is then the telescoping dt^2 sum |F|^2/(8m) of the whole
// force, gravity included.
struct Ledger {
  double K_grains = 0, K_rot = 0, K_plate = 0, U_elastic = 0, U_t = 0, U_r = 0, U_spring = 0, U_pressure = 0;
  double U_gravity = 0;  // -sum m g . x over the grains (with gravity)
  double D = 0, D_n = 0, D_t = 0, D_slide = 0, D_r = 0, W_drive = 0, E_total = 0, residual = 0;
};

// Translational kinetic energy of the grains.
double kinetic_energy_grains(const System& s);
// Rotational kinetic energy of the grains, sum I |w|^2 / 2.
double rotational_energy_grains(const System& s);
Ledger ledger(const System& s);
// Starts the books afresh: D (and its parts) = W_drive = 0 and E0 = the
// current E_total. Needs a current force evaluation (s.last) for U_elastic.
void reset_ledger(System& s);

}  // namespace granref
