#pragma once
// Velocity Verlet for the grains and the rigid top plate, with the dashpot
// evaluated from the half-step velocity (as LAMMPS and most DEM codes do):
//
//   v(t+dt/2) = v(t) + F(t)/m dt/2            w(t+dt/2) = w(t) + tau(t)/I dt/2
//   x(t+dt)   = x(t) + v(t+dt/2) dt
//   F(t+dt)   = F(x(t+dt), v(t+dt/2), w(t+dt/2), xi(t) + v_t dt)
//   v(t+dt)   = v(t+dt/2) + F(t+dt)/m dt/2    w(t+dt)   = w(t+dt/2) + tau(t+dt)/I dt/2
//
// (the rotation only with friction; spheres carry no orientation). The
// contact histories advance once per step, in the evaluation at x(t+dt).
// Second order for velocity-independent forces; with the dashpot the lagged
// velocity makes it first order (restitution error O(dt), docs/design.md).
// Alongside, it accumulates the ledger's path integrals, each force's work
// by the trapezoid over the step's actual displacement v(t+dt/2) dt:
//   D       += -(F(t) + F(t+dt))/2 . v(t+dt/2) dt - [U(t+dt) - U(t)]
//              (contacts: their work, torques on spins included, less their
//              elastic energy's gain, U = U_n + U_t)
//   W_drive += dt * V_d * k_m * <X_end - X>    (trapezoid over the drift)
// With these the books close at second order: K(t+dt) - K(t) equals the
// trapezoid of the total force's work over the step up to the telescoping
// dt^2 |F|^2/(8m) (docs/design.md "Energy ledger"). D's parts by mechanism
// (normal dashpot, tangential dashpot, sliding) are accumulated from the
// evaluation's rates, at first order. After each step it runs the guard.
#include <stdexcept>
#include <string>

#include "granref/core/system.hpp"
#include "granref/core/errors.hpp"  // InstabilityError, thrown by the guard
#include "granref/engine/engine.hpp"

namespace granref {

struct StepConfig {
  double dt = 5e-3;
  double max_overlap = 0.1;  // guard: any overlap above this stops the run
};

// Evaluates the forces of the current state and the plate's total force.
// dt_history > 0: the contact histories advance by it and become the state's
// (once per accepted step); 0: an observation, the history is not advanced.
// With walls (engine/walls.hpp) their contacts' forces are added after the
// engine's, their totals to s.last; with gravity m g on every grain.
void evaluate_forces(System& s, Engine& engine, double dt_history = 0.0);
// D_normal += dt P_n, D_tangential += dt P_t, D_slide += E_slide (s.last).
void accumulate_dissipation_rates(System& s, double dt);
// v += h F/m for the grains and the top plate (the forces of the last evaluation).
void kick(System& s, double h);
// x += h v for the grains, the top plate and the spring end; W_drive by the
// trapezoid over the drift (exact for its linear motion).
void drift(System& s, double h);
// step += 1 and t = t_origin + (step - step_origin) dt (a new origin if dt changed).
void advance_clock(System& s, double dt);
// One velocity-Verlet step of s.
void velocity_verlet_step(System& s, Engine& engine, const StepConfig& config);
// Throws InstabilityError if the state is not finite or an overlap is beyond
// the bound. Its message blames dt below kAmpleStepsPerContact grain-grain
// contact times per step (twice the ~10 velocity Verlet's accuracy needs), and
// the contacts' softness against integrate.max_overlap above.
constexpr double kAmpleStepsPerContact = 20.0;
void check_stability(const System& s, const StepConfig& config);
// The end of every accepted step of every method: the clock advanced, then
// the stability check. With `dissipated` (the step's normal dissipation, by
// the methods whose only loss is the normal dashpot), D and D_normal += it first.
void finish_step(System& s, const StepConfig& config);
void finish_step(System& s, const StepConfig& config, double dissipated);

}  // namespace granref
