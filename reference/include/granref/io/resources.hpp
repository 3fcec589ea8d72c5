#pragma once
// Files the granref program uses beside itself (the plotting scripts, the
// adapters `validate --code yade` runs), found the same way in a build tree
// and in an installed tree (KIND: plots or adapters):
//   1. $GRANREF_PLOTS_DIR or $GRANREF_ADAPTERS_DIR, if set;
//   2. <dir of the running granref>/../share/granref/KIND  (cmake --install);
//   3. the source tree the program was built from: validation/KIND.
// Returns an absolute path; throws std::runtime_error naming every place
// tried if the file is in none.
#include <string>
#include <vector>

namespace granref {

std::string plot_script(const std::string& name, const std::string& source_dir);
std::string adapter_script(const std::string& name, const std::string& source_dir);

// Runs /usr/bin/python3 (Debian's, which has matplotlib) on the plotting
// script `name` with args, without a shell; returns its exit status (127 if
// it could not be started). Throws as plot_script() when the script is found
// nowhere.
int run_plot_script(const std::string& name, const std::vector<std::string>& args, const std::string& source_dir);

}  // namespace granref
