#pragma once
// The packing scene: a dense packing in motion, for comparing forces and
// short trajectories between codes (`granref validate`, export-lammps
// --agitate). A dense random packing is made by dynamics, so this scene
// starts from a prepared stick-slip state (protocol/prepare.hpp:
// prepared_stick_slip) and gives its grains random velocities and spins:
// normal components of rms v_rms and w_rms from Philox stream `stream` of
// `seed` (scene/agitate.hpp). Every contact is new (no history), as in any
// other code's input.
#include <cstdint>

#include "granref/core/random.hpp"
#include "granref/core/system.hpp"
#include "granref/scene/agitate.hpp"
#include "granref/scene/scene.hpp"

namespace granref {

struct PackingSpec {
  double v_rms = 0.3, w_rms = 0.6;
  std::uint64_t seed = 1;
  std::uint64_t stream = rng_stream::export_agitation;
};

inline System packing(System prepared, const PackingSpec& spec) {
  agitate_grains(prepared, spec.seed, spec.stream, spec.v_rms, spec.w_rms);
  prepared.history.clear();
  prepared.scene = SceneKind::packing;
  check_scene_state(prepared, SceneKind::packing);
  return prepared;
}

}  // namespace granref
