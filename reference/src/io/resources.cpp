#include "granref/io/resources.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace granref {

std::string plot_script(const std::string& name, const std::string& source_dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("GRANREF_PLOTS_DIR")) tried.push_back(fs::path(env) / name);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);  // Linux: the running program
  if (!ec) tried.push_back(exe.parent_path().parent_path() / "share" / "granref" / "plots" / name);
  if (!source_dir.empty()) tried.push_back(fs::path(source_dir) / "validation" / "plots" / name);
  std::string where;
  for (const auto& p : tried) {
    if (fs::is_regular_file(p, ec)) return p.string();
    where += (where.empty() ? "" : ", ") + p.string();
  }
  throw std::runtime_error("the plotting script " + name + " is in none of: " + where +
                           " (set GRANREF_PLOTS_DIR to its folder)");
}

}  // namespace granref
