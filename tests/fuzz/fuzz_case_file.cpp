// Fuzz target: a case file (TOML) through the case parser and its checks.
#include "contract.hpp"
#include "granref/io/case_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  return granref::fuzz::hold([&] {
    const granref::Params P = granref::parse_case(granref::fuzz::text(data, size), "fuzz.toml");
    granref::validate(P, "fuzz.toml");
    granref::validate_replica(P, "fuzz.toml");
  });
}
