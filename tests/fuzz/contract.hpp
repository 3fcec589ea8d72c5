#pragma once
// The contract every fuzz target holds a parser of outside input to: any
// input parses, or is refused with granref's own error (InputError, which
// names the file and the field); anything else escaping the parser (another
// exception type, a crash, a sanitizer report, a hang past libFuzzer's
// -timeout, an allocation past its -malloc_limit_mb) is a finding.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "granref/core/errors.hpp"

namespace granref::fuzz {

template <class Parse>
int hold(Parse&& parse) {
  try {
    parse();
  } catch (const InputError&) {
    // refused, naming why: the contract
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz contract broken: %s escaped the parser: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}

inline std::string text(const unsigned char* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace granref::fuzz
