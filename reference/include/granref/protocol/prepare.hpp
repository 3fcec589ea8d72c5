#pragma once
// Preparing the stick-slip scene (docs/design.md "Preparation"): the
// engine for a state, the compression under p, the drive spring's start,
// and the packing scene made from them.
#include <functional>
#include <string>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"
#include "granref/engine/engine.hpp"
#include "granref/scene/stick_slip.hpp"

namespace granref {

// An engine for a system: its box and contact table, P's skin and threads.
// The System's own constants are the source; the Params form is for a
// stick-slip scene about to be built from P (the same derivation).
EngineConfig engine_config_for(const System& s, const IntegrateParams& integrate);
EngineConfig engine_config_for(const Params& P);

struct PrepareReport {
  double t = 0.0;            // preparation time used
  long long steps = 0;
  double K_per_grain = 0.0;  // at the end
  double Z_top = 0.0;        // top plate height at rest
  double gap = 0.0;          // mean height of the grain column, Z_top - bottom surface
};

// Compression under p: velocity Verlet with an extra background drag
// (velocities scaled by exp(-drag dt) each step, a preparation device only)
// until grains and plate are at rest and the contacts carry the pressure.
// Throws std::runtime_error if not at rest by prepare.t_max.
PrepareReport prepare_packing(System& s, Engine& engine, const Params& P,
                              const std::function<void(double t)>& progress = {});

// Attaches the drive spring with zero stretch (X_end = X), sets V_d, resets
// the clock to t = 0 and starts the ledger.
void start_drive(System& s, Engine& engine, const Params& P);

// P's stick-slip scene built, prepared on engine_kind and its drive started:
// the state a driven run begins from.
System prepared_stick_slip(const Params& P, const std::string& engine_kind);

}  // namespace granref
