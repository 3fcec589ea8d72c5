#pragma once
// A LAMMPS data file, read as it is (io/ builds nothing: the state is made
// from it above, validate/lammps_state.hpp).
//
// Accepted: the header's atom and atom-type counts and the box (xlo xhi, ylo
// yhi, zlo zhi; a tilted box is refused), then an Atoms section of
// atom_style sphere (or LIGGGHTS' granular) rows
//   id type diameter density x y z [ix iy iz]
// and an optional Velocities section (id vx vy vz wx wy wz). Sections of
// coefficients (Pair Coeffs, PairIJ Coeffs) are skipped and listed (the law
// is the case file's); any other section is refused.
//
// Refused, naming the file, the line and the reason: a missing Atoms section;
// an Atoms section with fewer or more rows than the header's count (a file cut
// short); a Velocities section that does not list every atom once; an atom
// listed twice; a type outside [1, atom types]; a row of the wrong length; a
// value that is not a finite number; a header count that the file's size
// cannot hold (each Atoms row takes at least 14 bytes), refused before
// anything is stored.
#include <array>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "granref/core/errors.hpp"

namespace granref {

struct LammpsAtom {
  std::uint64_t id = 0;
  int type = 0;
  double diameter = 0, density = 0;
  std::array<double, 3> x{}, v{}, w{};  // position in the box as written, velocity, angular velocity
  std::array<long long, 3> image{};     // image flags (0 when the row has none)
};

struct LammpsData {
  std::string path;
  long long n_atoms = 0;
  int n_types = 0;
  std::array<double, 3> lo{}, hi{};
  std::vector<LammpsAtom> atoms;  // ascending id
  bool has_velocities = false;    // a Velocities section (every atom listed)
  std::vector<std::string> skipped_sections;
};

LammpsData read_lammps_data(const std::string& path);
// The same from a stream of `bytes` bytes (the bound on the header's count),
// named `source` in its errors.
LammpsData parse_lammps_data(std::istream& in, const std::string& source, std::uintmax_t bytes);

}  // namespace granref
