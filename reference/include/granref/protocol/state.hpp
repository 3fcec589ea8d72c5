#pragma once
// A checkpoint made a runnable state: io/ parses a file (io/checkpoint.hpp);
// here, above it, what a file written before the contact model was recorded
// lacks is derived from its parameters (the stick-slip scene's model:
// scene/stick_slip.hpp contact_model_for), and the arrays are checked to
// make a state of the scene they name (scene/scene.hpp check_scene_state).
// Every command that runs or measures a checkpoint's state loads it here.
#include <string>

#include "granref/io/checkpoint.hpp"

namespace granref {

// Throws CheckpointError naming the file and the reason.
void complete_checkpoint(Checkpoint& c, const std::string& source);
Checkpoint load_checkpoint(const std::string& path);
Checkpoint load_checkpoint_bytes(const std::string& bytes, const std::string& source);

}  // namespace granref
