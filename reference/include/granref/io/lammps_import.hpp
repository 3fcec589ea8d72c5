#pragma once
// A LAMMPS data file as a granref state (granref import-lammps): a user's own
// configuration, to run granref's engines, `granref forces`, `export-lammps
// --from`, `bench` or `resume` on.
//
// Accepted: atom_style sphere (or LIGGGHTS' granular) rows
//   id type diameter density x y z [ix iy iz]
// an optional Velocities section (id vx vy vz wx wy wz), the box (periodic in
// x and y: Lx = xhi - xlo, Ly = yhi - ylo; z is read as open, since a data
// file does not say which boundaries are periodic: a periodic-z state, e.g.
// a cooling gas, is not imported as one). Types: 1 mobile grain, 2 fixed
// sphere, 3 member of the rigid top plate (granref export-lammps' numbering).
// granref's model is monodisperse: every diameter must be one d, every grain
// one mass m (density x pi d^3 / 6); the top plate's mass M is the sum of its
// members', its velocity their mean (they must move together). The contact
// law, pressure and drive come from the case P; the drive spring starts at
// rest length (X_end = X). Anything else is refused with the line and the
// reason.
#include <string>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"

namespace granref {

struct ImportedState {
  System system;
  Params params;  // P with scene.N, Lx, Ly, d, m, top_plate_mass as the file has them
};

ImportedState import_lammps_data(const std::string& path, const Params& P);

}  // namespace granref
