// Fuzz target: a LAMMPS deck's plate series as granref validate reads it back
// (rows every 20 steps to step 100).
#include <sstream>

#include "contract.hpp"
#include "granref/io/lammps_dump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  return granref::fuzz::hold([&] {
    std::istringstream in(granref::fuzz::text(data, size));
    granref::read_plate_series(in, "fuzz.series", 100, 20);
  });
}
