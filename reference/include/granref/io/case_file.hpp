#pragma once
// Case files (TOML). Sections and keys mirror Params one to one; an empty
// file is the paper's scene. Every key has a type and an accepted range; a
// file with an unknown key, a wrong type or a value out of range is refused
// as a whole, with a message naming the key and the range, before any work.
#include <stdexcept>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "granref/core/errors.hpp"
#include "granref/core/params.hpp"

namespace granref {

class CaseError : public InputError {
 public:
  using InputError::InputError;
};

Params parse_case(const std::string& toml_text, const std::string& source = "case");

// A case file's parameters, or the built-in defaults for an empty path.
Params load_case_or_defaults(const std::string& path);

// What a command's flags override in a case (unset: keep the case's), and
// their merging, for every command the same.
struct Overrides {
  std::optional<std::string> out_dir, prefix;
  std::optional<double> delta, Q, tau_max;
  std::optional<int> bins_per_decade, workers;
  bool snapshots = false;
};
void apply_overrides(Params& P, const Overrides& o);
// Parameters a run stored (a checkpoint's, a campaign folder's case.toml):
// written in full by params_to_toml, so a key they lack is younger than they
// are and takes the value that reproduces their writer (contact.mu = 0: the
// frictionless model, from before friction existed), not today's default.
Params parse_stored_case(const std::string& toml_text, const std::string& source);
Params load_case(const std::string& path, bool stored = false);
// Cross-field checks (geometry, guard vs plate tightness); parse_case calls it.
void validate(const Params& P, const std::string& source = "case");
// What a replica needs besides validate(): sampling intervals of at least one step.
void validate_replica(const Params& P, const std::string& source = "case");

// Every parameter, by section, as JSON (for the outputs' metadata) and TOML.
nlohmann::json params_to_json(const Params& P);
std::string params_to_toml(const Params& P);

}  // namespace granref
