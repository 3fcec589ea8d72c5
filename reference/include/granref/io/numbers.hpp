#pragma once
// One strict number parser for the text files granref reads (its TSV files,
// LAMMPS data files and dumps): the whole token must be a number, else none.
// "nan" and "inf" parse (as strtod reads them); callers that need finite
// values check std::isfinite.
#include <cstdlib>
#include <optional>
#include <string>

namespace granref {

inline std::optional<double> parse_number(const std::string& token) {
  if (token.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size()) return std::nullopt;
  return v;
}

}  // namespace granref
