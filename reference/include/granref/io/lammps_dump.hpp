#pragma once
// What another code writes back to granref validate: a LAMMPS (or LIGGGHTS)
// custom dump of every atom's state, and the deck's plate series
// (io/lammps_export.hpp). Read as they are; anything missing, malformed or
// out of order is a DataFileError naming the file, the step and the reason.
#include <istream>
#include <map>
#include <string>
#include <vector>

#include "granref/io/lammps_data.hpp"

namespace granref {

// The last frame of a custom dump, as columns by name: every frame must list
// n_atoms rows of finite numbers, the last must be at expect_step, and it must
// hold the columns id, x..z, vx..vz, omegax..omegaz, fx..fz, tqx..tqz.
using DumpFrame = std::map<std::string, std::vector<double>>;
DumpFrame read_dump_last_frame(std::istream& in, const std::string& source, long long expect_step, std::size_t n_atoms);

// The plate series: "step X VX F" rows after a '#' title, one every `every`
// steps (a row at step 0 is skipped) up to `steps`.
struct PlateRow {
  long long step;
  double X, VX, F;
};
std::vector<PlateRow> read_plate_series(std::istream& in, const std::string& source, long long steps, long long every);

}  // namespace granref
