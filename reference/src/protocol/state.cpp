#include "granref/protocol/state.hpp"

#include <stdexcept>
#include <utility>

#include "granref/scene/scene.hpp"
#include "granref/scene/stick_slip.hpp"

namespace granref {

namespace {
constexpr std::pair<CheckpointKind, const char*> kKindNames[] = {
    {CheckpointKind::driven, "driven"},         {CheckpointKind::replica_start, "replica_start"},
    {CheckpointKind::replica_running, "replica_running"}, {CheckpointKind::replica_end, "replica_end"},
    {CheckpointKind::exported, "export"},       {CheckpointKind::imported, "import"},
    {CheckpointKind::tiled, "tile"},
};
}  // namespace

const char* kind_name(CheckpointKind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return name;
  throw std::logic_error("kind_name: a CheckpointKind without a name");
}

nlohmann::json protocol_record(CheckpointKind kind, nlohmann::json fields) {
  fields["kind"] = kind_name(kind);
  return fields;
}

std::string kind_text(const nlohmann::json& protocol) {
  return protocol.is_object() && protocol.contains("kind") ? protocol.at("kind").dump() : "none";
}

std::optional<CheckpointKind> kind_of(const nlohmann::json& protocol) {
  if (!protocol.is_object()) return std::nullopt;
  const auto it = protocol.find("kind");
  if (it == protocol.end() || !it->is_string()) return std::nullopt;
  for (const auto& [k, name] : kKindNames)
    if (*it == name) return k;
  return std::nullopt;
}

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
