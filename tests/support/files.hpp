#pragma once
// Whole-file reads for tests that compare outputs byte for byte.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace granref::test {
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace granref::test
