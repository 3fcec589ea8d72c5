// Fuzz target: a LAMMPS custom dump as granref validate reads it back (its
// last frame, 2 atoms at step 16, as the fake-lmp seeds have it).
#include <sstream>

#include "contract.hpp"
#include "granref/io/lammps_dump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  return granref::fuzz::hold([&] {
    std::istringstream in(granref::fuzz::text(data, size));
    granref::read_dump_last_frame(in, "fuzz.dump", 16, 2);
  });
}
