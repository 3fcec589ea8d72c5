#pragma once
// An equivalent LAMMPS scene for a granref state (the peer of the performance comparison and of the force-by-force check):
//   <dir>/scene.data   atom_style sphere: id type diameter density x y z, and velocities
//                      (type 1 grain, 2 bottom plate, 3 top plate; density gives each particle mass m)
//   <dir>/in.granref   the deck: units lj, boundary p p m, pair_style gran/hooke with
//                      k_t = gamma_t = mu = 0 when granref is frictionless, gran/hooke/history
//                      with granref's k_t, gamma_t and mu otherwise (the same law: history
//                      projected after adding v_t dt, Coulomb on the whole normal force,
//                      torques -R n x F_t), the bottom plate frozen (not integrated;
//                      fix freeze makes LAMMPS take m_eff = m against it, as granref's
//                      immovable plate), the top plate one rigid body moving in x and z
//                      (fix rigid single, force * on off on, no torque), spring and pressure
//                      as one fix addforce of equal-style variables, fix nve/sphere for the grains,
//                      the Verlet skin as granref's, pairs inside one plate excluded.
// Differences, by construction of LAMMPS's law (docs/validation-of-other-codes.md):
//  - gran/hooke damps with m_eff gamma_n v_n, one gamma_n for all pairs. granref
//    sets eta per pair kind so that every kind rebounds with e (contact.damping =
//    "restitution"); the deck uses gamma_n = eta_gg / m_eff,gg (grain-grain exact);
//    grain-plate contacts then damp with m_eff gamma_n instead of eta_gp (e = 0.88
//    becomes 0.84 against the fixed plate). With contact.damping = "mass_velocity"
//    granref uses LAMMPS' convention and the two laws are the same for every pair;
//  - LAMMPS clamps nothing either (gran/hooke may pull at the end of a contact, like granref
//    with contact.clamp = false);
//  - the top plate's mass is the sum of its members' (one m each: the default M = N_plate m).
#include <stdexcept>
#include <string>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"

namespace granref {

// A contact law the target code's deck does not express (what() names the
// law and what is exported): `granref validate` reports a case needing it as
// not run on that code, not as the code's failure.
struct LawNotExported : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct LammpsExport {
  std::string data, deck;  // paths written
  double gamma_n = 0.0;
};

// Writes the scene of state s (built from P) for `steps` steps of LAMMPS;
// dump_every > 0 adds a dump of every atom's state, force and torque
// (<dir>/dump.forces, 17 digits, the columns of write_forces_dump) every so many steps;
// series_every > 0 (a state with a top plate) prints the plate's path every
// so many steps to <dir>/plate.series: step, X (its centre of mass), VX and
// the drive spring's force k_m (X_end - X), 15 digits (LAMMPS' substitution).
LammpsExport export_lammps(const System& s, const Params& P, const std::string& dir, long long steps,
                           long long dump_every = 0, long long series_every = 0);

// The neutral input of granref's adapter protocol (docs/validation-of-other-
// codes.md "Bringing your own code"): <dir>/scene.data (the data file
// export_lammps writes) and <dir>/case.json, the law in the code's-eye view
// (per pair of atom types: k_n, eta_n, m_eff; k_t, gamma_t, mu; rolling;
// the one gamma_n of the mass_velocity convention), the walls, gravity, the
// plates and their drive, the time step, the number of steps and the dump
// schedule. Everything a deck needs; nothing of granref's own file formats.
void export_adapter_input(const System& s, const Params& P, const std::string& dir, long long steps,
                          long long dump_every = 0, long long series_every = 0);

// The same state for LIGGGHTS (atom_style granular, the same data file):
// pair gran model hooke/stiffness tangential history with absolute damping, so
// that k_n, k_t, eta and m_eff gamma_t are given per pair of atom types from
// granref's contact table (granref's law for every pair kind, whichever
// contact.damping); coefficientFriction = mu; limitForce as contact.clamp.
// Only the hooke normal model without rolling: LawNotExported otherwise.
LammpsExport export_liggghts(const System& s, const Params& P, const std::string& dir, long long steps,
                             long long dump_every = 0, long long series_every = 0);

}  // namespace granref
