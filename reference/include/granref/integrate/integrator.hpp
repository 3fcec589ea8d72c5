#pragma once
// Every time integrator of granref behind one interface, for both engines and
// any scene (grains, the rigid top plate, the moving spring end, the ledger).
// Each method states its order and what it assumes (methods()); the
// work-precision study (validation/accuracy, docs/accuracy.md) measures both.
//
//   velocity_verlet            kick-drift-kick, dashpot from v(t+dt/2)          (the default)
//   velocity_verlet_predicted  as above, dashpot from v(t+dt/2) + a(t) dt/2, a prediction of v(t+dt)
//   position_verlet            drift-kick-drift (leapfrog), forces at x(t+dt/2) with v(t)
//   symplectic_euler           v += a(x, v) dt, then x += v dt
//   rk4                        Boost.Odeint runge_kutta4 on (x, v, D, W_drive)
//   dopri5                     Boost.Odeint controlled runge_kutta_dopri5, error tolerance `tolerance`
//                              (absolute and relative), as many sub-steps per dt as it needs
//   rkn_sb3a                   Boost.Odeint symplectic_rkn_sb3a_mclachlan (4th order, 6 stages)
//
// After step() the positions, velocities, clock and ledger are at t + dt, but
// the forces and s.last may belong to an intermediate stage: call
// synchronize() before reading s.last or p.f (observers do). Cost is counted
// in force evaluations: those the method needs (force_evaluations) apart
// from those made only to observe (observation_evaluations).
#include <memory>
#include <string>
#include <vector>

#include "granref/core/system.hpp"
#include "granref/engine/engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"

namespace granref {

enum class Method { velocity_verlet, velocity_verlet_predicted, position_verlet, symplectic_euler, rk4, dopri5, rkn_sb3a };

struct MethodInfo {
  Method method;
  const char* name;
  int order_conservative;  // global order of the error for velocity-independent forces
  int order_damped;        // ... with the dashpot (velocity-dependent forces)
  int evaluations_per_step;// force evaluations per dt (0: adaptive)
  const char* assumes;
};

const std::vector<MethodInfo>& methods();
const MethodInfo& method_info(Method m);
// Every method's name, in the table's order (the accepted values of integrate.method).
std::vector<std::string> method_names();
// Throws std::invalid_argument naming the accepted names.
Method parse_method(const std::string& name);

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual const MethodInfo& info() const = 0;
  // Advances s by config.dt; runs the instability guard at the end.
  virtual void step(System& s, Engine& engine) = 0;
  // Makes p.f, s.last and the plate's force those of the current state.
  void synchronize(System& s, Engine& engine);
  // Called when s was changed from outside (a checkpoint, a velocity rescale):
  // forces are recomputed before the next step where the method needs them.
  void invalidate() { current_ = false; }
  // Declares that p.f and s.last already hold the forces of the state, as a
  // checkpoint or a previous velocity-Verlet step leaves them (velocity
  // Verlet's F(x(t), v(t - dt/2))): the first step then reuses them, which
  // keeps a resumed run bitwise identical to an uninterrupted one.
  void assume_forces_current() { current_ = true; }
  const StepConfig& config() const { return config_; }
  long long force_evaluations = 0;
  long long observation_evaluations = 0;

 protected:
  explicit Integrator(const StepConfig& config) : config_(config) {}
  // Forces at the current state, counted as the method's own.
  void evaluate(System& s, Engine& engine);
  void ensure_current(System& s, Engine& engine) { if (!current_) evaluate(s, engine); }
  void mark_stale() { current_ = false; }
  // Throws std::invalid_argument naming the method if s has friction: only
  // velocity Verlet integrates rotation and advances histories once per step.
  void require_frictionless(const System& s) const;
  StepConfig config_;
  bool current_ = false;
};

// tolerance: dopri5's error tolerance (ignored by the fixed-step methods).
std::unique_ptr<Integrator> make_integrator(Method m, const StepConfig& config, double tolerance = 1e-6);

}  // namespace granref
