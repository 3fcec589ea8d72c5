#include "granref/scene/stick_slip.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "granref/core/random.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/observe/ledger.hpp"
#include "granref/scene/plate.hpp"

namespace granref {

contact::ContactTable contact_table_for(const Params& P) {
  // inverse masses by body kind: grain 1/m, bottom plate 0 (fixed), top plate 1/M
  return contact::ContactTable::make(P.scene.d, P.contact.k_n, P.contact.e, P.contact.clamp,
                                     {1.0 / P.scene.m, 0.0, 1.0 / P.scene.top_plate_mass},
                                     contact::parse_damping(P.contact.damping))
      .with_friction(P.contact.mu, P.contact.kt_over_kn, P.contact.gamma_t);
}

Box box_for(const Params& P) { return Box{P.scene.Lx, P.scene.Ly}; }

EngineConfig engine_config_for(const Params& P) {
  return EngineConfig{box_for(P), contact_table_for(P), P.integrate.skin, P.integrate.threads};
}

EngineConfig engine_config_for(const System& s, const IntegrateParams& integrate) {
  return EngineConfig{s.box, s.contact, integrate.skin, integrate.threads};
}

System build_stick_slip(const Params& P) {
  const SceneParams& sc = P.scene;
  System s;
  s.box = box_for(P);
  s.m = sc.m;
  s.contact = contact_table_for(P);
  s.pressure_force = sc.pressure * sc.Lx * sc.Ly;

  PlateSpec spec{sc.Lx, sc.Ly, sc.d, sc.plate_density, sc.plate_roughness, sc.plate_block_overlap,
                 sc.seed, 0};
  const PlateLayout bottom = make_tight_plate(spec);
  spec.stream = 1;
  const PlateLayout top = make_tight_plate(spec);

  // Grains: jittered lattice above the bottom plate.
  const double a = P.prepare.spacing;
  const int nx = int(std::floor(sc.Lx / a)), ny = int(std::floor(sc.Ly / a));
  if (nx < 1 || ny < 1) throw std::invalid_argument("prepare.spacing exceeds the box");
  const double ax = sc.Lx / nx, ay = sc.Ly / ny;
  const double jitter = 0.49 * (a - sc.d);  // keeps every pair at distance > d
  Rng rng(sc.seed, rng_stream::grain_placement);
  const double z_first = sc.plate_roughness + a;
  double z_last = z_first;
  for (int k = 0; k < sc.N; ++k) {
    const int i = k % nx, j = (k / nx) % ny, l = k / (nx * ny);
    const double z = z_first + l * a;
    z_last = std::max(z_last, z);
    s.p.add((i + 0.5) * ax + rng.uniform(-jitter, jitter), (j + 0.5) * ay + rng.uniform(-jitter, jitter),
            z + rng.uniform(-jitter, jitter), Body::grain);
  }
  s.n_grains = s.p.size();

  s.bottom_begin = s.p.size();
  for (std::size_t k = 0; k < bottom.x.size(); ++k) s.p.add(bottom.x[k], bottom.y[k], bottom.s[k], Body::fixed);
  s.bottom_end = s.p.size();

  // Top plate: members at z = Z_ref - s; Z is their mean (the centre of mass).
  TopPlate& T = s.top;
  T.present = true;
  T.M = sc.top_plate_mass;
  const double Z_ref = z_last + a + sc.plate_roughness;
  const double s_mean = std::accumulate(top.s.begin(), top.s.end(), 0.0) / double(top.s.size());
  const double x_mean = std::accumulate(top.x.begin(), top.x.end(), 0.0) / double(top.x.size());
  T.X = x_mean;
  T.Z = Z_ref - s_mean;
  T.begin = s.p.size();
  for (std::size_t k = 0; k < top.x.size(); ++k) {
    T.ox.push_back(top.x[k] - x_mean);
    T.oy.push_back(top.y[k]);
    T.oz.push_back(s_mean - top.s[k]);
    s.p.add(top.x[k], top.y[k], Z_ref - top.s[k], Body::top_plate);
  }
  T.end = s.p.size();
  sync_top_plate(s);
  return s;
}

PrepareReport prepare_packing(System& s, Engine& engine, const Params& P,
                              const std::function<void(double)>& progress) {
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  const double damp = std::exp(-P.prepare.drag * cfg.dt);
  const double k_m = s.k_m;
  s.k_m = 0.0;  // spring detached while preparing
  s.V_d = 0.0;
  evaluate_forces(s, engine);
  PrepareReport rep;
  const long long check_every = std::max<long long>(1, std::llround(1.0 / cfg.dt));
  const double t0 = s.t;
  bool at_rest = false;
  while (s.t - t0 < P.prepare.t_max) {
    velocity_verlet_step(s, engine, cfg);
    for (std::size_t i = 0; i < s.n_grains; ++i) { s.p.vx[i] *= damp; s.p.vy[i] *= damp; s.p.vz[i] *= damp; }
    if (s.contact.friction())
      for (std::size_t i = 0; i < s.n_grains; ++i) { s.p.wx[i] *= damp; s.p.wy[i] *= damp; s.p.wz[i] *= damp; }
    s.top.VX *= damp;
    s.top.VZ *= damp;
    if (s.step % check_every != 0) continue;
    if (progress) progress(s.t - t0);
    const double k = kinetic_energy_grains(s) / std::max<std::size_t>(1, s.n_grains);
    const double v_top = std::hypot(s.top.VX, s.top.VZ);
    // At rest: grains and plate still, and the contacts carry the pressure.
    at_rest = k < P.prepare.rest_ke && v_top < P.prepare.rest_plate_speed &&
              std::abs(s.top.FZ) < 1e-3 * s.pressure_force;
    if (at_rest) break;
  }
  if (!at_rest)
    throw std::runtime_error("the packing did not come to rest within prepare.t_max = " +
                             std::to_string(P.prepare.t_max) + " (raise prepare.t_max or prepare.drag)");
  s.k_m = k_m;
  rep.t = s.t - t0;
  rep.steps = s.step;
  rep.K_per_grain = kinetic_energy_grains(s) / std::max<std::size_t>(1, s.n_grains);
  rep.Z_top = s.top.Z;
  double bottom_surface = 0.0;
  for (std::size_t i = s.bottom_begin; i < s.bottom_end; ++i) bottom_surface += s.p.z[i];
  bottom_surface /= std::max<std::size_t>(1, s.bottom_end - s.bottom_begin);
  rep.gap = s.top.Z - bottom_surface;
  return rep;
}

void start_drive(System& s, Engine& engine, const Params& P) {
  s.k_m = P.drive.k_m;
  s.V_d = P.drive.V_d;
  s.X_end = s.top.X;
  s.t = 0.0;
  s.step = 0;
  s.t_origin = 0.0;
  s.step_origin = 0;
  evaluate_forces(s, engine);
  reset_ledger(s);
}

}  // namespace granref
