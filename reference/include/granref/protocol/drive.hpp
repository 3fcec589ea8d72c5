#pragma once
// The driven run (MODEL.md "Protocol" 1-2): build the stick-slip scene,
// prepare the packing under p, attach the spring and drive at V_d, detect
// slips, and write under output.dir:
//   <prefix>.series.tsv  time series: plate state and every ledger term
//   <prefix>.slips.tsv   slip catalogue
//   <prefix>.json        every parameter, derived constants and the run's outcome
//   <prefix>.dump        LAMMPS-dump snapshots (only if run.dump_every > 0)
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "granref/core/params.hpp"
#include "granref/observe/slip_detector.hpp"
#include "granref/scene/stick_slip.hpp"

namespace granref {

struct DriveReport {
  PrepareReport prepare;
  std::vector<Slip> slips;
  std::optional<Slip> ongoing;  // a slip still under way when the run stopped
  double t_end = 0.0;
  long long steps = 0;
  double wall_seconds = 0.0;
  double seconds_per_particle_step = 0.0;
  std::string error;            // non-empty if the run stopped unstable
  std::vector<std::string> files;
};

// progress(phase, t, t_max) is called about once per unit of time.
DriveReport run_driven(const Params& P,
                       const std::function<void(const char*, double, double)>& progress = {});

}  // namespace granref
