#pragma once
// Flat walls (core/system.hpp Wall): every grain against every wall, the
// contact law's own (contact/contact_law.hpp) with the wall as the pair's j,
// of infinite radius and mass, at rest:
//
//   h       the grain's height above a floor (z - z_w), below a ceiling (z_w - z)
//   delta   R_i - h                       (> 0 in contact)
//   n       from the grain to the wall: -e_z for a floor, +e_z for a ceiling
//   dv      v_wall - v_i = -v_i, the wall's spin 0
//   inputs  m_eff = m_i, R_eff = R_i, the grain's lever arm R_i
//
// The force on the grain is the law's -f (its sign rule's side i); the wall
// takes the rest and is not integrated. The contacts' histories are the
// wall's own (System::wall_history, keys pair_key(grain, wall), ascending),
// advanced as the pairs' are: by dt once per accepted step, not at dt = 0.
// Both engines' states get these forces, after their own, from one loop
// (evaluate_forces, integrate/velocity_verlet.hpp): O(N W) and read top to
// bottom, like the reference engine. Needs the state's own sizes (the law's
// R_eff and contact distance are the grain's radius), which give_walls makes.
#include <vector>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"

namespace granref {

// Adds every wall contact's force and torque to p's, and returns their
// totals; next receives their histories advanced by dt_history (0: observe).
ForceSummary wall_forces(Particles& p, std::size_t n_grains, const std::vector<Wall>& walls,
                         const contact::ContactModel& model, const ContactHistory& history, ContactHistory& next,
                         double dt_history);

// Gives the state these walls: a state of equal spheres first gets them as
// its own sizes (radius d/2, grains' mass m), so that its law knows radii.
// Throws std::invalid_argument for a box periodic in z (a wall needs z open).
void give_walls(System& s, std::vector<Wall> walls);

// A case file's [[wall]] tables and [gravity] given to a state (walls as
// give_walls does); refused with a top plate, whose weight the model leaves out.
void give_walls_and_gravity(System& s, const Params& P);

}  // namespace granref
