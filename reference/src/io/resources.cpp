#include "granref/io/resources.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace granref {

namespace {
// kind: "plots" or "adapters"; env: the variable that names its folder.
std::string resource_file(const std::string& kind, const char* env_var, const std::string& name,
                          const std::string& source_dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> tried;
  if (const char* env = std::getenv(env_var)) tried.push_back(fs::path(env) / name);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);  // Linux: the running program
  if (!ec) tried.push_back(exe.parent_path().parent_path() / "share" / "granref" / kind / name);
  if (!source_dir.empty()) tried.push_back(fs::path(source_dir) / "validation" / kind / name);
  std::string where;
  for (const auto& p : tried) {
    if (fs::is_regular_file(p, ec)) return fs::absolute(p).string();
    where += (where.empty() ? "" : ", ") + p.string();
  }
  throw std::runtime_error("the " + std::string(kind == "plots" ? "plotting script " : "adapter ") + name +
                           " is in none of: " + where + " (set " + env_var + " to its folder)");
}
}  // namespace

std::string plot_script(const std::string& name, const std::string& source_dir) {
  return resource_file("plots", "GRANREF_PLOTS_DIR", name, source_dir);
}

std::string adapter_script(const std::string& name, const std::string& source_dir) {
  return resource_file("adapters", "GRANREF_ADAPTERS_DIR", name, source_dir);
}

int run_plot_script(const std::string& name, const std::vector<std::string>& args, const std::string& source_dir) {
  const std::string script = plot_script(name, source_dir);
  std::vector<std::string> argv_s = {"/usr/bin/python3", script};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return 127;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace granref
