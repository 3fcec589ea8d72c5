#pragma once
// Which scene built a state (scene/scene.hpp). A state carries it, and so does
// its checkpoint, so that a reader knows what it holds without guessing from
// the particles (a periodic z, a top plate, ...).
#include <cstdint>
#include <stdexcept>
#include <string>

namespace granref {

enum class SceneKind : std::uint8_t {
  stick_slip,  // the paper's: grains between a fixed and a driven rough plate
  collision,   // two bodies, or a body and a fixed sphere: normal and oblique impacts
  packing,     // a prepared stick-slip packing with random velocities and spins
  cooling,     // a homogeneous granular gas in a box periodic in x, y and z
  toy,         // one rattler in a cage of fixed or tethered grains
  imported,    // another code's configuration (granref import-lammps)
};

inline const char* scene_name(SceneKind k) {
  switch (k) {
    case SceneKind::stick_slip: return "stick_slip";
    case SceneKind::collision: return "collision";
    case SceneKind::packing: return "packing";
    case SceneKind::cooling: return "cooling";
    case SceneKind::toy: return "toy";
    case SceneKind::imported: return "imported";
  }
  return "?";
}

inline SceneKind parse_scene_kind(const std::string& name) {
  for (SceneKind k : {SceneKind::stick_slip, SceneKind::collision, SceneKind::packing, SceneKind::cooling,
                      SceneKind::toy, SceneKind::imported})
    if (name == scene_name(k)) return k;
  throw std::invalid_argument("unknown scene '" + name +
                              "' (accepted: stick_slip, collision, packing, cooling, toy, imported)");
}

}  // namespace granref
