#pragma once
// What every output's JSON records besides the parameters: the constants the
// model derives from them (per contact kind: m_eff, eta, t_c, clamped e) and
// the scene's particle counts.
#include <nlohmann/json.hpp>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"

namespace granref {

nlohmann::json derived_json(const System& s, const Params& P);

}  // namespace granref
