#pragma once
// An equivalent LAMMPS scene for a granref state (the peer of issue 6):
//   <dir>/scene.data   atom_style sphere: id type diameter density x y z, and velocities
//                      (type 1 grain, 2 bottom plate, 3 top plate; density gives each particle mass m)
//   <dir>/in.granref   the deck: units lj, boundary p p m, pair_style gran/hooke with
//                      k_t = gamma_t = mu = 0 (frictionless, like granref), the bottom plate
//                      not integrated, the top plate one rigid body moving in x and z
//                      (fix rigid single, force * on off on, no torque), spring and pressure
//                      as one fix addforce of equal-style variables, fix nve/sphere for the grains,
//                      the Verlet skin as granref's, pairs inside one plate excluded.
// Differences, by construction of LAMMPS's law (documented in docs/performance.md):
//  - gran/hooke damps with m_eff gamma_n v_n, one gamma_n for all pairs. granref
//    sets eta per pair kind so that every kind rebounds with e; the deck uses
//    gamma_n = eta_gg / m_eff,gg (grain-grain exact); grain-plate contacts then
//    damp with m_eff gamma_n instead of eta_gp (e = 0.88 becomes 0.841 against the
//    fixed plate, 0.879 against the top plate);
//  - LAMMPS clamps nothing either (gran/hooke may pull at the end of a contact, like granref
//    with contact.clamp = false);
//  - the top plate's mass is the sum of its members' (one m each: the default M = N_plate m).
#include <string>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"

namespace granref {

struct LammpsExport {
  std::string data, deck;  // paths written
  double gamma_n = 0.0;
};

// Writes the scene of state s (built from P) for `steps` steps of LAMMPS.
LammpsExport export_lammps(const System& s, const Params& P, const std::string& dir, long long steps);

}  // namespace granref
