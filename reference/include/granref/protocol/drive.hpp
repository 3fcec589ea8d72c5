#pragma once
// The driven run (docs/protocol.md): build the stick-slip scene,
// prepare the packing under p, attach the spring and drive at V_d, detect
// slips, and write under output.dir:
//   <prefix>.series.tsv       time series: plate state and every ledger term
//   <prefix>.slips.tsv        slip catalogue
//   <prefix>.json             every parameter, derived constants and the run's outcome
//   <prefix>.dump             LAMMPS-dump snapshots (only if run.dump_every > 0)
//   <prefix>.slip-NNNN.ckpt   checkpoint at the end t_s of slip NNNN (replicas start here)
//   <prefix>.latest.ckpt      rolling checkpoint every run.checkpoint_every
// A run stopped in the middle (killed, unstable) can be resumed from any of
// its checkpoints: resume_driven() cuts the .partial outputs back to what the
// checkpoint recorded and carries on; the result is bitwise the uninterrupted run.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "granref/core/params.hpp"
#include "granref/observe/slip_detector.hpp"
#include "granref/protocol/prepare.hpp"

namespace granref {

struct DriveReport {
  PrepareReport prepare;
  std::vector<Slip> slips;
  std::optional<Slip> ongoing;  // a slip still under way when the run stopped
  double t_end = 0.0;
  long long steps = 0;
  double wall_seconds = 0.0;    // of this invocation
  double seconds_per_particle_step = 0.0;
  std::string error;            // non-empty if the run stopped unstable
  // Why the run stopped: "t_max" (run.t_max reached), "stop_after_slips"
  // (that many slips ended), "instability" (error says why), "signal" (a stop
  // was requested, protocol/stop.hpp: outputs left .partial, resumable).
  std::string stop_reason;
  std::vector<std::string> files;
  std::vector<std::string> slip_checkpoints;  // index k: checkpoint at t_s of slip k
  System final_state;           // the state at the end (for tests and callers)
};

using Progress = std::function<void(const char* phase, double t, double t_max)>;

// progress(phase, t, t_max) is called about once per unit of time.
DriveReport run_driven(const Params& P, const Progress& progress = {});
// Resumes from a checkpoint written by run_driven (parameters are the stored
// ones; output.dir is where the outputs and their .partial files are).
// Throws CheckpointError for an unusable checkpoint.
DriveReport resume_driven(const std::string& checkpoint, const Progress& progress = {},
                          const std::string& output_dir = "");

std::string slip_checkpoint_path(const Params& P, int slip_index);

}  // namespace granref
