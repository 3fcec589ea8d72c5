#pragma once
// The energy ledger (MODEL.md "Energy bookkeeping"). Every term is an energy
// in k_m d^2; signs are such that, exactly, in continuous time
//
//   E_total = K_grains + K_plate + U_elastic + U_spring + U_pressure + D - W_drive
//
// is constant: D (dissipated, >= 0) is what the dashpots took out, W_drive
// what the moving spring end put in, U_pressure = p Lx Ly Z_top the potential
// of the constant pressure force. residual = E_total - E0, E0 being E_total
// at the last reset; it vanishes as dt -> 0 at the integrator's order.
#include "granref/core/system.hpp"

namespace granref {

struct Ledger {
  double K_grains = 0, K_plate = 0, U_elastic = 0, U_spring = 0, U_pressure = 0;
  double D = 0, W_drive = 0, E_total = 0, residual = 0;
};

double kinetic_energy_grains(const System& s);
Ledger ledger(const System& s);
// Starts the books afresh: D = W_drive = 0 and E0 = the current E_total.
// Needs a current force evaluation (s.last) for U_elastic.
void reset_ledger(System& s);

}  // namespace granref
