// Fuzz target: a checkpoint's bytes, parsed and made a runnable state.
#include "contract.hpp"
#include "granref/protocol/state.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  return granref::fuzz::hold([&] { granref::load_checkpoint_bytes(granref::fuzz::text(data, size), "fuzz.ckpt"); });
}
