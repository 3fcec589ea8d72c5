// The fixed-step methods written out (velocity Verlet and its predicted-
// velocity variant, position Verlet, symplectic Euler), the method table and
// the factory. The Boost.Odeint methods are in odeint_integrators.cpp.
#include "granref/integrate/integrator.hpp"

#include <algorithm>
#include <stdexcept>

#include "odeint_integrators.hpp"

namespace granref {

const std::vector<MethodInfo>& methods() {
  static const std::vector<MethodInfo> table = {
      {Method::velocity_verlet, "velocity_verlet", 2, 1, 1,
       "symplectic for velocity-independent forces; the dashpot sees the half-step velocity (lag dt/2)"},
      {Method::velocity_verlet_predicted, "velocity_verlet_predicted", 2, 2, 1,
       "dashpot from the predicted v(t+dt) = v(t) + a(t) dt, error O(dt^2); not symplectic with the dashpot"},
      {Method::position_verlet, "position_verlet", 2, 1, 1,
       "symplectic for velocity-independent forces; the dashpot sees v(t) at x(t+dt/2) (lag dt/2)"},
      {Method::symplectic_euler, "symplectic_euler", 1, 1, 1,
       "symplectic, first order; the dashpot sees v(t)"},
      {Method::rk4, "rk4", 4, 4, 4,
       "general ODE solver, smooth right-hand side; not symplectic (energy drifts); the contact onset is a kink"},
      {Method::dopri5, "dopri5", 5, 5, 0,
       "adaptive (error per unit step below the tolerance), smooth right-hand side; sub-steps at every contact onset"},
      {Method::rkn_sb3a, "rkn_sb3a", 4, 1, 6,
       "separable Hamiltonian (force from positions only): symplectic, 4th order; "
       "the dashpot sees the momentum of the previous stage (first order)"},
  };
  return table;
}

const MethodInfo& method_info(Method m) {
  for (const auto& i : methods())
    if (i.method == m) return i;
  throw std::logic_error("method_info: unknown method");
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const auto& i : methods()) names.emplace_back(i.name);
  return names;
}

Method parse_method(const std::string& name) {
  for (const auto& i : methods())
    if (name == i.name) return i.method;
  std::string names;
  for (const auto& n : method_names()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown integrator '" + name + "' (accepted: " + names + ")");
}

void Integrator::evaluate(System& s, Engine& engine) {
  evaluate_forces(s, engine);
  ++force_evaluations;
  current_ = true;
}

void Integrator::synchronize(System& s, Engine& engine) {
  if (current_) return;
  evaluate_forces(s, engine);
  ++observation_evaluations;
  current_ = true;
}

void Integrator::require_frictionless(const System& s) const {
  if (!s.walls.empty() || gravity_on(s))
    throw std::invalid_argument(std::string("integrate.method = \"") + info().name +
                                "\" has no flat walls nor gravity; accepted with them: velocity_verlet");
  if (own_sizes(s))
    throw std::invalid_argument(std::string("integrate.method = \"") + info().name +
                                "\" takes every grain's mass as the scene's m: with grains of their own sizes "
                                "and masses, accepted: velocity_verlet");
  if (!s.contact.friction()) return;
  throw std::invalid_argument(std::string("integrate.method = \"") + info().name +
                              "\" cannot run with friction (contact.mu > 0): it evaluates forces at trial states "
                              "or does not integrate rotation, and a contact history must advance once per "
                              "accepted step; accepted with friction: velocity_verlet");
}

namespace {

class VelocityVerlet final : public Integrator {
 public:
  explicit VelocityVerlet(const StepConfig& c) : Integrator(c) {}
  const MethodInfo& info() const override { return method_info(Method::velocity_verlet); }
  void step(System& s, Engine& engine) override {
    ensure_current(s, engine);
    velocity_verlet_step(s, engine, config_);  // one evaluation, at x(t+dt): current afterwards
    ++force_evaluations;
  }
};

class VelocityVerletPredicted final : public Integrator {
 public:
  explicit VelocityVerletPredicted(const StepConfig& c) : Integrator(c) {}
  const MethodInfo& info() const override { return method_info(Method::velocity_verlet_predicted); }
  void step(System& s, Engine& engine) override {
    require_frictionless(s);
    ensure_current(s, engine);
    const double dt = config_.dt;
    kick(s, 0.5 * dt);
    drift(s, dt);
    // v_pred = v(t+dt/2) + a(t) dt/2 = v(t) + a(t) dt: the kick again, on a copy.
    Particles& p = s.p;
    vhx_.assign(p.vx.begin(), p.vx.begin() + long(s.n_grains));
    vhy_.assign(p.vy.begin(), p.vy.begin() + long(s.n_grains));
    vhz_.assign(p.vz.begin(), p.vz.begin() + long(s.n_grains));
    const double VX_half = s.top.VX, VZ_half = s.top.VZ;
    kick(s, 0.5 * dt);
    evaluate(s, engine);  // members take the predicted plate velocity too
    std::copy(vhx_.begin(), vhx_.end(), p.vx.begin());
    std::copy(vhy_.begin(), vhy_.end(), p.vy.begin());
    std::copy(vhz_.begin(), vhz_.end(), p.vz.begin());
    s.top.VX = VX_half; s.top.VZ = VZ_half;
    kick(s, 0.5 * dt);
    sync_top_plate(s);
    finish_step(s, config_, dt * s.last.P_dissipation);
  }

 private:
  std::vector<double> vhx_, vhy_, vhz_;
};

class PositionVerlet final : public Integrator {
 public:
  explicit PositionVerlet(const StepConfig& c) : Integrator(c) {}
  const MethodInfo& info() const override { return method_info(Method::position_verlet); }
  void step(System& s, Engine& engine) override {
    require_frictionless(s);
    const double dt = config_.dt;
    drift(s, 0.5 * dt);
    evaluate(s, engine);  // at x(t+dt/2) with v(t)
    const double P = s.last.P_dissipation;
    kick(s, dt);
    drift(s, 0.5 * dt);
    sync_top_plate(s);
    mark_stale();
    finish_step(s, config_, dt * P);
  }
};

class SymplecticEuler final : public Integrator {
 public:
  explicit SymplecticEuler(const StepConfig& c) : Integrator(c) {}
  const MethodInfo& info() const override { return method_info(Method::symplectic_euler); }
  void step(System& s, Engine& engine) override {
    require_frictionless(s);
    ensure_current(s, engine);
    const double dt = config_.dt;
    const double dissipated = dt * s.last.P_dissipation;  // left rectangle: P(x(t), v(t))
    kick(s, dt);
    drift(s, dt);
    evaluate(s, engine);  // F(x(t+dt), v(t+dt)): the next step's kick, and current
    finish_step(s, config_, dissipated);
  }
};

}  // namespace

std::unique_ptr<Integrator> make_integrator(Method m, const StepConfig& config, double tolerance) {
  if (!(config.dt > 0.0)) throw std::invalid_argument("make_integrator: dt must be > 0");
  switch (m) {
    case Method::velocity_verlet: return std::make_unique<VelocityVerlet>(config);
    case Method::velocity_verlet_predicted: return std::make_unique<VelocityVerletPredicted>(config);
    case Method::position_verlet: return std::make_unique<PositionVerlet>(config);
    case Method::symplectic_euler: return std::make_unique<SymplecticEuler>(config);
    case Method::rk4: return make_rk4(config);
    case Method::dopri5:
      if (!(tolerance > 0.0)) throw std::invalid_argument("make_integrator: dopri5 tolerance must be > 0");
      return make_dopri5(config, tolerance);
    case Method::rkn_sb3a: return make_rkn_sb3a(config);
  }
  throw std::logic_error("make_integrator: unknown method");
}

}  // namespace granref
