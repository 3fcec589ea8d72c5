// Fuzz target: a LAMMPS data file, read, then made a state with the defaults.
#include <sstream>

#include "contract.hpp"
#include "granref/io/lammps_data.hpp"
#include "granref/validate/lammps_state.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  return granref::fuzz::hold([&] {
    std::istringstream in(granref::fuzz::text(data, size));
    const granref::LammpsData d = granref::parse_lammps_data(in, "fuzz.data", size);
    granref::Params P;
    state_from_lammps(d, P, granref::ImportRoles{{2}, {3}, false}, "defaults");
  });
}
