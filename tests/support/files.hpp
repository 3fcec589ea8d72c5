#pragma once
// Whole-file reads for tests that compare outputs byte for byte, and scratch
// folders of their own.
#include <unistd.h>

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
// A scratch folder under the system's temporary directory, named after the
// test and this process: test processes of two build trees (or two ctest
// runs) never share one.
inline std::filesystem::path scratch_dir(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("granref-test-" + name + "-" + std::to_string(::getpid()));
}
}  // namespace granref::test
