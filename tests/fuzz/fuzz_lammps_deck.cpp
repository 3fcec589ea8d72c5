// Fuzz target: a user's LAMMPS deck read for its law (granref import-lammps --deck).
#include "contract.hpp"
#include "granref/io/lammps_deck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  return granref::fuzz::hold([&] { granref::parse_lammps_deck(granref::fuzz::text(data, size), "fuzz.in", granref::Params{}); });
}
