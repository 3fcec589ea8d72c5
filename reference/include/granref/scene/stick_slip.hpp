#pragma once
// The paper's scene: N grains between a fixed rough bottom plate and a rigid
// rough top plate of mass M, pushed down by the pressure p and pulled along x
// by the drive spring k_m whose end moves at V_d (docs/model.md).
//
// Particle order: grains [0, N), bottom plate [N, N + nb), top plate after.
// z: bottom plate grains at z = s in [0, roughness]; grains start on a
// jittered lattice (spacing >= prepare.spacing > d, so no overlap) above it;
// top plate grains at z = Z_ref - s, just above the highest grain.
#include <functional>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"
#include "granref/engine/engine.hpp"

namespace granref {

// The box and the contact table of P's scene: the one derivation of each
// (build_stick_slip puts them in the System; checkpoints re-derive them).
Box box_for(const Params& P);
contact::ContactTable contact_table_for(const Params& P);
// An engine for a system: its box and contact table, P's skin and threads.
// The System's own constants are the source; the Params form is for a
// scene about to be built from P (the same derivation).
EngineConfig engine_config_for(const System& s, const IntegrateParams& integrate);
EngineConfig engine_config_for(const Params& P);

// Grains placed without overlap between the two plates; nothing moves yet,
// drive spring detached (k_m = 0), ledger not started.
System build_stick_slip(const Params& P);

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

}  // namespace granref
