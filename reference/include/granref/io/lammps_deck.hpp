#pragma once
// A user's LAMMPS input deck, read for its contact law (`granref import-lammps
// DATA --deck IN`) and made a replay of a data file (`granref replay-deck IN
// DATA`): the deck's own pair style, walls and gravity, with read_data and a
// dump, so that a state is compared with LAMMPS running the user's law, not
// one granref wrote for it (docs/validation-of-other-codes.md "The DEM
// developer's path").
//
// Read, line by line (comments cut at '#', '&' joining lines):
//   pair_style gran/hooke | gran/hooke/history | gran/hertz/history Kn Kt gamma_n gamma_t xmu dampflag
//                (Kt NULL: 2/7 Kn; gamma_t NULL: gamma_n / 2; gran/hertz/history's
//                coefficients as LAMMPS takes them, contact.lammps_coefficients)
//   pair_style granular with pair_coeff * * (or per type: hertz/material) of
//                hooke kn damp ... damping mass_velocity, tangential linear_history kt x_gamma_t mu,
//                rolling sds kr gamma_r mu_r; or hertz/material E e nu damping tsuji tangential
//                mindlin NULL|kt x_gamma_t mu (a type's own material; two types' pair only as the
//                physical mixing of theirs); limit_damping
//   timestep dt
//   fix ID group wall/gran <the pair's law> zplane lo hi    (a floor at lo, a ceiling at hi)
//   fix ID group gravity g vector x y z
//   fix ID group nve/sphere
// Set-up and output commands (units, atom_style, boundary, region, lattice,
// create_*, set, group, velocity, neighbor, thermo, dump, run, write_data,
// ...) are read past; fix pour and fix deposit too (they insert atoms, not a
// law). Anything else that would change the dynamics granref cannot
// express: refused, naming the file, the line and what granref accepts. A
// variable in a law's line (${...}, v_name) is refused too: the deck must
// give its numbers.
#include <string>
#include <vector>

#include "granref/core/errors.hpp"
#include "granref/core/params.hpp"

namespace granref {

class DeckError : public InputError {
 public:
  using InputError::InputError;
};

struct LammpsDeck {
  std::string path;
  Params params;                        // the base parameters with the deck's law, step, walls, gravity, materials
  std::vector<std::string> read;        // what each law line gave, for the summary ("IN:12: pair_style ...")
  std::vector<std::string> set_up, law; // its lines, kept for a replay: before read_data, and after it
  bool periodic_z = false;              // boundary p p p
};

// base: what the deck does not set (pressure, drive, ...), a case file's or the defaults.
LammpsDeck read_lammps_deck(const std::string& path, const Params& base);
// The same from the deck's text, named `source` in its errors.
LammpsDeck parse_lammps_deck(const std::string& text, const std::string& source, const Params& base);

// The replay of data_file (as the deck's own set-up, read_data, its law and
// fixes) for `steps` steps with a dump of every particle every `dump_every`:
// DIR/in.replay, the data file copied to DIR/scene.data.
void write_replay_deck(const LammpsDeck& deck, const std::string& data_file, const std::string& dir, long long steps,
                       long long dump_every);

}  // namespace granref
