#include "granref/protocol/state.hpp"

#include <stdexcept>

#include "granref/scene/scene.hpp"
#include "granref/scene/stick_slip.hpp"

namespace granref {

void complete_checkpoint(Checkpoint& c, const std::string& source) {
  System& s = c.system;
  try {
    if (!c.contact_recorded) {
      s.contact = contact_model_for(c.params);
      c.contact_recorded = true;
    }
    check_scene_state(s, s.scene);
  } catch (const std::logic_error& e) {  // check_scene_state's, and a model no law implements
    throw CheckpointError(source + ": not a usable granref checkpoint: " + e.what());
  }
}

Checkpoint load_checkpoint(const std::string& path) {
  Checkpoint c = read_checkpoint(path);
  complete_checkpoint(c, path);
  return c;
}

Checkpoint load_checkpoint_bytes(const std::string& bytes, const std::string& source) {
  Checkpoint c = parse_checkpoint(bytes, source);
  complete_checkpoint(c, source);
  return c;
}

}  // namespace granref
