#pragma once
// The command-line tools that run physics on a checkpoint's state, as library
// calls (the program only wires flags to them):
//  - bench_checkpoints: time velocity-Verlet steps of states on one engine.
//    With several checkpoints each runs the same number of particle-steps
//    (the first runs `steps`) in `rounds` interleaved chunks, so that all of
//    them see the same machine and their ratios are not skewed by its speed
//    drifting from one minute to the next.
//  - tile_checkpoint: a state repeated nx x ny times in x and y (scene/tile.hpp),
//    its parameters re-read through the case parser (every key's range applies
//    to the tile: scene.N <= 1e7), contact table re-derived (the tiled plate's
//    mass), forces evaluated afresh, ledger restarted.
//  - export_lammps_state: a state for LAMMPS (io/lammps_export.hpp): a
//    checkpoint's, or the case's scene prepared as `granref run` prepares it;
//    optionally agitated; contact histories dropped (a data file holds none);
//    start.ckpt written beside the deck, the state LAMMPS gets.
//  - import_lammps_checkpoint: a LAMMPS data file (validate/lammps_state.hpp) as a
//    checkpoint, forces evaluated, ledger started: a user's own configuration
//    for `granref forces`, `export-lammps --from`, `bench`, `tile`, `resume`.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"
#include "granref/io/lammps_export.hpp"
#include "granref/validate/lammps_state.hpp"

namespace granref {

// One JSON object per checkpoint: steps, seconds, seconds_per_particle_step, ...
std::vector<nlohmann::json> bench_checkpoints(const std::vector<std::string>& checkpoints, const std::string& engine,
                                              long long steps, int threads, double skin, int rounds);

struct TiledState {
  Params params;
  System system;
};
// Throws CaseError when the tile breaks a parameter's range.
TiledState tile_checkpoint(const std::string& checkpoint, int nx, int ny);

struct ExportedState {
  LammpsExport deck;
  std::size_t histories_dropped = 0;
  std::string start_checkpoint;
};
// from: a checkpoint (empty: the case P's scene, prepared). agitate > 0: grain
// speeds of rms agitate and spins of rms 2 agitate / d (seeded by scene.seed).
ExportedState export_lammps_state(const Params& P, const std::string& from, const std::string& dir, long long steps,
                                  long long dump_every, double agitate);

// The data file's state (validate/lammps_state.hpp), forces evaluated, ledger
// started, written to checkpoint; returns it with what was assumed.
ImportedState import_lammps_checkpoint(const std::string& data, const Params& P, const ImportRoles& roles,
                                       const std::string& law_source, const std::string& checkpoint);

}  // namespace granref
