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
// Refuses (InputError) what the scene cannot run, before anything runs: its
// plates with walls or gravity, a guard looser than the plates' block,
// material constants, and a step too coarse for the contact (below).
StickSlipSpec stick_slip_spec(const Params& P);

// The fewest steps per grain-grain contact a case runs without
// integrate.allow_coarse_step: velocity Verlet's energy drift and ledger
// residual on the paper's scene reach the percent there (docs/accuracy.md),
// while its stability limit on a dense packing lies near 2.2 steps.
constexpr double kMinStepsPerContact = 10.0;
// The shortest grain-grain contact the case's law can make: hooke's damped
// half-period pi / sqrt(k_n/m_eff - (eta/2m_eff)^2); for hertz (model H) that
// of its local stiffness at the overlap bound, 3/2 k_n sqrt(delta/d) with its
// dashpot eta sqrt(delta/d) at delta = integrate.max_overlap d, the stiffest
// it gets before the guard stops the run.
double shortest_contact_time(const Params& P);
// Throws InputError naming integrate.dt (and replica.dt when set), t_c and
// the accepted dt when a step resolves that contact in fewer than
// kMinStepsPerContact steps and integrate.allow_coarse_step is false.
void check_steps_per_contact(const Params& P);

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
