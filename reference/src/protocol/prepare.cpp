#include "granref/protocol/prepare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/observe/ledger.hpp"
#include "granref/protocol/cadence.hpp"

namespace granref {

EngineConfig engine_config_for(const Params& P) {
  return EngineConfig{box_for(P), contact_model_for(P), P.integrate.skin, P.integrate.threads};
}

EngineConfig engine_config_for(const System& s, const IntegrateParams& integrate) {
  return EngineConfig{s.box, s.contact, integrate.skin, integrate.threads};
}

PrepareReport prepare_packing(System& s, Engine& engine, const Params& P,
                              const std::function<void(double)>& progress) {
  if (P.prepare.frictionless && s.contact.friction()) {
    // Compressed without friction on an engine of the frictionless model; at
    // rest the model's own is switched back on. Its tangential and rolling
    // laws then start from no history and no spin, and the normal forces that
    // carry the pressure are the same, so the packing is still at rest.
    const contact::ContactModel model = s.contact;
    s.contact.tangential.mu = 0.0;
    s.contact.rolling = contact::Rolling::none;
    s.history.clear();
    auto frictionless = make_engine(engine.name(), engine_config_for(s, P.integrate));
    Params P0 = P;
    P0.prepare.frictionless = false;
    const PrepareReport rep = prepare_packing(s, *frictionless, P0, progress);
    s.contact = model;
    s.history.clear();
    std::fill(s.p.wx.begin(), s.p.wx.end(), 0.0);
    std::fill(s.p.wy.begin(), s.p.wy.end(), 0.0);
    std::fill(s.p.wz.begin(), s.p.wz.end(), 0.0);
    evaluate_forces(s, engine);
    return rep;
  }
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  const double damp = std::exp(-P.prepare.drag * cfg.dt);
  const double k_m = s.k_m;
  s.k_m = 0.0;  // spring detached while preparing
  s.V_d = 0.0;
  evaluate_forces(s, engine);
  PrepareReport rep;
  const double t0 = s.t;
  bool at_rest = false;
  Cadence cadence(cfg.dt);
  cadence
      .each_step([&](long long) {
        for (std::size_t i = 0; i < s.n_grains; ++i) { s.p.vx[i] *= damp; s.p.vy[i] *= damp; s.p.vz[i] *= damp; }
        if (s.contact.friction())
          for (std::size_t i = 0; i < s.n_grains; ++i) { s.p.wx[i] *= damp; s.p.wy[i] *= damp; s.p.wz[i] *= damp; }
        s.top.VX *= damp;
        s.top.VZ *= damp;
      })
      .every(cadence.steps_of(1.0), [&](long long) {
        if (progress) progress(s.t - t0);
        const double k = kinetic_energy_grains(s) / std::max<std::size_t>(1, s.n_grains);
        const double v_top = std::hypot(s.top.VX, s.top.VZ);
        // At rest: grains and plate still, and the contacts carry the pressure.
        at_rest = k < P.prepare.rest_ke && v_top < P.prepare.rest_plate_speed &&
                  std::abs(s.top.FZ) < 1e-3 * s.pressure_force;
      });
  long long k = s.step;
  cadence.run(k, std::numeric_limits<long long>::max(), [&] { velocity_verlet_step(s, engine, cfg); },
              [&] { return at_rest || !(s.t - t0 < P.prepare.t_max); });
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

System prepared_stick_slip(const Params& P, const std::string& engine_kind) {
  System s = build_stick_slip(P);
  auto engine = make_engine(engine_kind, engine_config_for(s, P.integrate));
  prepare_packing(s, *engine, P);
  start_drive(s, *engine, P);
  return s;
}

}  // namespace granref
