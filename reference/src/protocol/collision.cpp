#include "granref/protocol/collision.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/protocol/cadence.hpp"

namespace granref {

double measure_restitution(System& s, const std::function<void(System&)>& step, double d, long long max_steps) {
  double gap = 0.0;
  const double before = pair_normal_speed(s, d, gap);
  if (!(before < 0.0)) throw std::invalid_argument("measure_restitution: spheres are not approaching");
  bool touched = false, separated = false;
  double after = 0.0;
  Cadence cadence(1.0);  // counts steps only
  cadence.each_step([&](long long) {
    after = pair_normal_speed(s, d, gap);
    if (gap < 0.0) touched = true;
    separated = touched && gap > 0.0;  // velocities final
  });
  long long k = 0;
  cadence.run(k, max_steps, [&] { step(s); }, [&] { return separated; });
  if (!separated) throw std::runtime_error("measure_restitution: the collision did not end");
  return -after / before;
}

double measure_restitution(System& s, Engine& engine, double dt, long long max_steps) {
  const StepConfig cfg{dt, 0.5 * s.contact.d};
  evaluate_forces(s, engine);
  return measure_restitution(s, [&](System& sys) { velocity_verlet_step(sys, engine, cfg); }, s.contact.d, max_steps);
}

PhaseAveragedRestitution phase_averaged_restitution(BinaryCollisionSpec spec, double dt, int n_phases,
                                                    const std::string& engine_kind) {
  PhaseAveragedRestitution r{0.0, 1e300, -1e300};
  for (int k = 0; k < n_phases; ++k) {
    spec.gap = spec.speed * dt * (0.5 + k) / n_phases;
    System s = binary_collision(spec);
    const auto engine = make_engine(engine_kind, EngineConfig{s.box, s.contact});
    const double e = measure_restitution(s, *engine, dt);
    r.mean += e;
    r.min = std::min(r.min, e);
    r.max = std::max(r.max, e);
  }
  r.mean /= n_phases;
  return r;
}

}  // namespace granref
