#pragma once
// Velocity Verlet for the grains and the rigid top plate, with the dashpot
// evaluated from the half-step velocity (as LAMMPS and most DEM codes do):
//
//   v(t+dt/2) = v(t) + F(t)/m dt/2
//   x(t+dt)   = x(t) + v(t+dt/2) dt
//   F(t+dt)   = F(x(t+dt), v(t+dt/2))
//   v(t+dt)   = v(t+dt/2) + F(t+dt)/m dt/2
//
// Second order for velocity-independent forces; with the dashpot the lagged
// velocity makes it first order (restitution error O(dt), docs/design.md).
// Alongside, it accumulates the ledger's two path integrals:
//   D       += dt * P(x(t+dt), v(t+dt/2))        (dashpot dissipation, O(dt))
//   W_drive += dt * V_d * k_m * <X_end - X>      (trapezoid, O(dt^2))
// and after each force evaluation it runs the instability guard.
#include <stdexcept>
#include <string>

#include "granref/core/system.hpp"
#include "granref/engine/engine.hpp"

namespace granref {

struct StepConfig {
  double dt = 5e-3;
  double max_overlap = 0.1;  // guard: any overlap above this stops the run
};

// Thrown by the guard; what() names the step, the symptom and the likely cause.
class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(const std::string& what, long long step, double t)
      : std::runtime_error(what), step(step), t(t) {}
  long long step;
  double t;
};

// Places the top plate's members at the plate's position and velocity.
void sync_top_plate(System& s);
// Evaluates the forces of the current state (no time step) and the plate's total force.
void evaluate_forces(System& s, Engine& engine);
// v += h F/m for the grains and the top plate (the forces of the last evaluation).
void kick(System& s, double h);
// x += h v for the grains, the top plate and the spring end; W_drive by the
// trapezoid over the drift (exact for its linear motion).
void drift(System& s, double h);
// step += 1 and t = t_origin + (step - step_origin) dt (a new origin if dt changed).
void advance_clock(System& s, double dt);
// One velocity-Verlet step of s.
void velocity_verlet_step(System& s, Engine& engine, const StepConfig& config);
// Throws InstabilityError if the state is not finite or an overlap is beyond the bound.
void check_stability(const System& s, const StepConfig& config);

}  // namespace granref
