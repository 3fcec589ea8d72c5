#pragma once
// A LAMMPS data file (io/lammps_data.hpp) made a granref state: `granref
// import-lammps`, a user's own configuration for `granref forces`,
// `validate --state`, `export-lammps --from`, `bench` or `resume`.
//
// What it assumes is stated, never guessed:
//  - roles: every atom type is a mobile grain unless listed as fixed spheres
//    (--fixed-types) or as members of one rigid top plate translating in x and
//    z (--plate-types);
//  - the box: periodic in x and y over [xlo, xhi) and [ylo, yhi) (LAMMPS'
//    origin kept); z open unless the deck's boundary is periodic in z
//    (--periodic-z: [zlo, zhi)), which a data file does not say;
//  - the contact law, pressure and drive: the case file's (or the defaults,
//    only when asked for): a data file holds no law;
//  - LAMMPS' atom ids are kept through every output;
//  - granref's model is monodisperse with one grain mass: every diameter one
//    d, every grain one density; the top plate's mass is the sum of its
//    members', which must move as one body (velocity along y zero);
//  - contact histories start at zero (a data file holds none), and a data
//    file carries no gravity, walls or fixes: compare with a LAMMPS run of
//    the same data file (a replay), not with its live run.
// summary() says all of this, with the replay's commands.
#include <string>
#include <vector>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"
#include "granref/io/lammps_data.hpp"

namespace granref {

struct ImportRoles {
  std::vector<int> fixed_types, plate_types;  // every other type: mobile grains
  bool periodic_z = false;
};

struct ImportedState {
  System system;
  Params params;  // the case's, with scene.N, Lx, Ly, d, m, top_plate_mass as the file has them
  std::vector<std::string> summary;  // what was read and assumed, one line each
};

// law_source names where the contact law came from (a case file's path, or
// "granref's defaults (--defaults)"). Throws DataFileError for a file granref
// cannot represent, CaseError for parameters out of range, std::invalid_argument
// for roles naming a type the file does not have.
ImportedState state_from_lammps(const LammpsData& data, const Params& P, const ImportRoles& roles,
                                const std::string& law_source);

// The commands of a LAMMPS replay of an imported checkpoint, force for force:
// granref's deck for it (export-lammps --from), or the user's own deck made a
// replay of the data file (replay-deck, the import's law read from that deck).
std::vector<std::string> replay_commands(const std::string& checkpoint);
std::vector<std::string> replay_commands_of_deck(const std::string& checkpoint, const std::string& deck,
                                                 const std::string& data);

}  // namespace granref
