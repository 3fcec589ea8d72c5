#pragma once
// Forces of a state: every particle's force and torque at a checkpoint's
// state, and optionally after some velocity-Verlet steps, as LAMMPS-dump-style
// frames (io/output.hpp write_forces_frame), so that codes can be compared
// force by force. The first frame evaluates the state without advancing its
// contact histories (what LAMMPS' `run 0` does); later frames are those of
// the trajectory.
#include <string>

namespace granref {

// Writes frames at steps 0, every, 2 every, ... up to `steps` (every = 0: only step 0).
void write_forces_of_checkpoint(const std::string& checkpoint, const std::string& out, long long steps, long long every);

}  // namespace granref
