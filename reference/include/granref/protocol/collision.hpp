#pragma once
// Measuring the collision scene (scene/binary_collision.hpp): a collision run
// to its end through the protocol's step cadence, and its restitution.
#include <functional>
#include <string>

#include "granref/core/system.hpp"
#include "granref/engine/engine.hpp"
#include "granref/scene/binary_collision.hpp"

namespace granref {

// Runs the collision, one `step` at a time, until the spheres (diameter d)
// have touched and separated again, judged from their positions (so any
// integrator's step will do, also one whose stored forces are a stage's);
// returns the measured restitution -v_n(after)/v_n(before), each along the
// line of centres of its moment. Lets the step's exceptions (the instability
// guard's) through; throws std::runtime_error if not over within max_steps.
double measure_restitution(System& s, const std::function<void(System&)>& step, double d,
                           long long max_steps = 10000000);
// The same with velocity-Verlet steps of dt on engine.

double measure_restitution(System& s, Engine& engine, double dt, long long max_steps = 10000000);

// The restitution of spec's collision over n_phases initial gaps spread
// uniformly over one step of travel (gap = speed dt (k + 1/2) / n_phases), so
// that the contact begins at every phase of the step grid; engine_kind as for
// make_engine(). spec.gap is ignored.
struct PhaseAveragedRestitution {
  double mean = 0.0, min = 0.0, max = 0.0;
};
PhaseAveragedRestitution phase_averaged_restitution(BinaryCollisionSpec spec, double dt, int n_phases,
                                                    const std::string& engine_kind);

}  // namespace granref
