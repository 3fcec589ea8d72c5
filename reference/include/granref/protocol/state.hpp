#pragma once
// A checkpoint made a runnable state: io/ parses a file (io/checkpoint.hpp);
// here, above it, what a file written before the contact model was recorded
// lacks is derived from its parameters (the stick-slip scene's model:
// scene/stick_slip.hpp contact_model_for), and the arrays are checked to
// make a state of the scene they name (scene/scene.hpp check_scene_state).
// Every command that runs or measures a checkpoint's state loads it here.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "granref/io/checkpoint.hpp"

namespace granref {

// What wrote a checkpoint, the "kind" of its protocol record: which command
// can go on from it, and how (docs/protocol.md).
enum class CheckpointKind {
  driven,           // the driven run's rolling and slip-end checkpoints: resume, or start a replica at a slip
  replica_start,    // a replica's state at t_c with its classification: start it again
  replica_running,  // a replica's rolling checkpoint: resume it
  replica_end,      // a finished replica's end state: nothing to resume
  exported,         // `granref export-lammps`'s start state
  imported,         // `granref import-lammps`'s state from a LAMMPS data file
  tiled,            // `granref tile`'s state
};
const char* kind_name(CheckpointKind kind);
// The protocol record {"kind": name} merged with fields.
nlohmann::json protocol_record(CheckpointKind kind, nlohmann::json fields = nlohmann::json::object());
// The kind a protocol record names; nullopt without one or for a name this
// granref does not know.
std::optional<CheckpointKind> kind_of(const nlohmann::json& protocol);
// The record's kind as the file has it, for messages: "driven", or none.
std::string kind_text(const nlohmann::json& protocol);

// Throws CheckpointError naming the file and the reason.
void complete_checkpoint(Checkpoint& c, const std::string& source);
Checkpoint load_checkpoint(const std::string& path);
Checkpoint load_checkpoint_bytes(const std::string& bytes, const std::string& source);

}  // namespace granref
