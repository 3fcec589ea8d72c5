#pragma once
// The smallest scene: two spheres approaching head-on along a unit direction,
// no plates, no drive. The second sphere is either a grain (m_eff = m/2) or a
// fixed plate grain (m_eff = m). Used to measure restitution against the
// analytic e. Box large enough that no periodic image is ever near.
#include <array>
#include <functional>
#include <string>

#include "granref/core/system.hpp"

namespace granref {

struct BinaryCollisionSpec {
  double k_n = 1000.0, e = 0.88, m = 1.0, d = 1.0;
  bool clamp = false;
  bool against_plate = false;        // second sphere fixed (Body::fixed)
  double speed = 1.0;                // approach speed |v_n| before contact
  std::array<double, 3> direction{{1.0, 0.0, 0.0}};  // unit vector from sphere 0 to sphere 1
  double gap = 0.0;                  // initial surface gap (>= 0)
};

System binary_collision(const BinaryCollisionSpec& spec);

// The normal speed (v_1 - v_0).n of particles 0 and 1 along their line of
// centres n (negative: approaching) and their surface gap (centre distance - d).
double pair_normal_speed(const System& s, double d, double& gap);

// Runs the collision, one `step` at a time, until the spheres (diameter d)
// have touched and separated again, judged from their positions (so any
// integrator's step will do, also one whose stored forces are a stage's);
// returns the measured restitution -v_n(after)/v_n(before), each along the
// line of centres of its moment. Lets the step's exceptions (the instability
// guard's) through; throws std::runtime_error if not over within max_steps.
double measure_restitution(System& s, const std::function<void(System&)>& step, double d,
                           long long max_steps = 10000000);
// The same with velocity-Verlet steps of dt on engine.
class Engine;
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
