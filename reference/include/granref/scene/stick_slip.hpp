#pragma once
// The paper's scene: N grains between a fixed rough bottom plate and a rigid
// rough top plate of mass M, pushed down by the pressure p and pulled along x
// by the drive spring k_m whose end moves at V_d (docs/model.md). The
// scene places the bodies; protocol/prepare.hpp compresses them under p and
// attaches the spring.
//
// Particle order: grains [0, N), bottom plate [N, N + nb), top plate after.
// z: bottom plate grains at z = s in [0, roughness]; grains start on a
// jittered lattice (spacing >= prepare.spacing > d, so no overlap) above it;
// top plate grains at z = Z_ref - s, just above the highest grain.
#include "granref/core/params.hpp"
#include "granref/core/system.hpp"
#include "granref/scene/scene.hpp"

namespace granref {

// The scene's own parameters: its geometry and masses, the contact law, and
// the lattice spacing the grains start on.
struct StickSlipSpec {
  static constexpr SceneKind kind = SceneKind::stick_slip;
  SceneParams scene;
  ContactParams contact;
  double spacing = 1.1;
};
StickSlipSpec stick_slip_spec(const Params& P);

// The box and the contact model of the scene: the one derivation of each
// (build() puts them in the System; checkpoints of older versions re-derive them).
Box box_for(const SceneParams& scene);
contact::ContactModel contact_model_for(const SceneParams& scene, const ContactParams& contact,
                                        const std::vector<MaterialParams>& materials = {});
inline Box box_for(const Params& P) { return box_for(P.scene); }
inline contact::ContactModel contact_model_for(const Params& P) {
  return contact_model_for(P.scene, P.contact, P.materials);
}

// Grains placed without overlap between the two plates; nothing moves yet,
// drive spring detached (k_m = 0), ledger not started.
System build(const StickSlipSpec& spec);
inline System build_stick_slip(const Params& P) { return make_scene(stick_slip_spec(P)); }

}  // namespace granref
