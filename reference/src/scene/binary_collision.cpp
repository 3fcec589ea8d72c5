#include "granref/scene/binary_collision.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "granref/engine/engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"

namespace granref {

System binary_collision(const BinaryCollisionSpec& sp) {
  System s;
  s.box = Box{40.0, 40.0};
  s.m = sp.m;
  s.contact = contact::ContactTable::make(sp.d, sp.k_n, sp.e, sp.clamp, {1.0 / sp.m, 0.0, 0.0});
  const auto& n = sp.direction;
  const double sep = sp.d + sp.gap;
  // Centre the pair in the box, sphere 0 at -sep/2 n, sphere 1 at +sep/2 n.
  const double c = 20.0;
  s.p.add(c - 0.5 * sep * n[0], c - 0.5 * sep * n[1], c - 0.5 * sep * n[2], Body::grain);
  if (sp.against_plate) {
    s.p.add(c + 0.5 * sep * n[0], c + 0.5 * sep * n[1], c + 0.5 * sep * n[2], Body::fixed);
    s.p.vx[0] = sp.speed * n[0]; s.p.vy[0] = sp.speed * n[1]; s.p.vz[0] = sp.speed * n[2];
    s.n_grains = 1;
    s.bottom_begin = 1; s.bottom_end = 2;
  } else {
    s.p.add(c + 0.5 * sep * n[0], c + 0.5 * sep * n[1], c + 0.5 * sep * n[2], Body::grain);
    for (int k = 0; k < 2; ++k) {
      const double sign = k == 0 ? 0.5 : -0.5;
      s.p.vx[k] = sign * sp.speed * n[0]; s.p.vy[k] = sign * sp.speed * n[1]; s.p.vz[k] = sign * sp.speed * n[2];
    }
    s.n_grains = 2;
    s.bottom_begin = s.bottom_end = 2;
  }
  return s;
}

double pair_normal_speed(const System& s, double d, double& gap) {
  const double nx = s.p.x[1] - s.p.x[0], ny = s.p.y[1] - s.p.y[0], nz = s.p.z[1] - s.p.z[0];
  const double r = std::sqrt(nx * nx + ny * ny + nz * nz);
  gap = r - d;
  return ((s.p.vx[1] - s.p.vx[0]) * nx + (s.p.vy[1] - s.p.vy[0]) * ny + (s.p.vz[1] - s.p.vz[0]) * nz) / r;
}

double measure_restitution(System& s, const std::function<void(System&)>& step, double d, long long max_steps) {
  double gap = 0.0;
  const double before = pair_normal_speed(s, d, gap);
  if (!(before < 0.0)) throw std::invalid_argument("measure_restitution: spheres are not approaching");
  bool touched = false;
  for (long long k = 0; k < max_steps; ++k) {
    step(s);
    const double vn = pair_normal_speed(s, d, gap);
    if (gap < 0.0) touched = true;
    if (touched && gap > 0.0) return -vn / before;  // separated: velocities final
  }
  throw std::runtime_error("measure_restitution: the collision did not end");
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
