// Boost.Odeint steppers on granref's System. The state is one flat vector
//   [x, y, z, vx, vy, vz of the grains | X, Z, VX, VZ of the top plate | X_end | D, W_drive]
// so that the ledger's two path integrals are integrated at the method's own
// order (dD/dt = P, dW_drive/dt = V_d k_m (X_end - X)), and the spring end
// is a coordinate with dX_end/dt = V_d (the system is autonomous).
#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <sstream>

#include "odeint_integrators.hpp"

namespace granref {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

// Copies between System and the flat state; rhs() evaluates the forces.
struct FlatView {
  std::size_t n = 0;  // grains
  std::size_t size() const { return 6 * n + 7; }

  void pack(const System& s, State& y) const {
    y.resize(size());
    const Particles& p = s.p;
    for (std::size_t i = 0; i < n; ++i) {
      y[i] = p.x[i]; y[n + i] = p.y[i]; y[2 * n + i] = p.z[i];
      y[3 * n + i] = p.vx[i]; y[4 * n + i] = p.vy[i]; y[5 * n + i] = p.vz[i];
    }
    double* t = &y[6 * n];
    t[0] = s.top.X; t[1] = s.top.Z; t[2] = s.top.VX; t[3] = s.top.VZ; t[4] = s.X_end; t[5] = s.D; t[6] = s.W_drive;
  }
  void unpack(const State& y, System& s) const {
    Particles& p = s.p;
    for (std::size_t i = 0; i < n; ++i) {
      p.x[i] = y[i]; p.y[i] = y[n + i]; p.z[i] = y[2 * n + i];
      p.vx[i] = y[3 * n + i]; p.vy[i] = y[4 * n + i]; p.vz[i] = y[5 * n + i];
    }
    const double* t = &y[6 * n];
    if (s.top.present) { s.top.X = t[0]; s.top.Z = t[1]; s.top.VX = t[2]; s.top.VZ = t[3]; }
    s.X_end = t[4]; s.D = t[5]; s.W_drive = t[6];
  }
  // dy/dt at y; the forces of s are then those of y.
  void rhs(const State& y, State& dydt, System& s, Engine& engine) const {
    unpack(y, s);
    evaluate_forces(s, engine);
    dydt.resize(size());
    const Particles& p = s.p;
    const double inv_m = 1.0 / s.m;
    for (std::size_t i = 0; i < n; ++i) {
      dydt[i] = p.vx[i]; dydt[n + i] = p.vy[i]; dydt[2 * n + i] = p.vz[i];
      dydt[3 * n + i] = inv_m * p.fx[i]; dydt[4 * n + i] = inv_m * p.fy[i]; dydt[5 * n + i] = inv_m * p.fz[i];
    }
    double* d = &dydt[6 * n];
    const bool plate = s.top.present;
    d[0] = plate ? s.top.VX : 0.0;
    d[1] = plate ? s.top.VZ : 0.0;
    d[2] = plate ? s.top.FX / s.top.M : 0.0;
    d[3] = plate ? s.top.FZ / s.top.M : 0.0;
    d[4] = s.V_d;
    d[5] = s.last.P_dissipation;
    d[6] = (plate && s.k_m != 0.0) ? s.V_d * s.k_m * (s.X_end - s.top.X) : 0.0;
  }
};

// The end of every flat-state step: the new state into s, forces stale.
class FlatStepper : public Integrator {
 protected:
  using Integrator::Integrator;
  void finish(System& s, const FlatView& view, const State& y) {
    const double D_before = s.D;
    view.unpack(y, s);
    s.D_normal += s.D - D_before;
    sync_top_plate(s);
    mark_stale();
    finish_step(s, config_);
  }
};

class Rk4 final : public FlatStepper {
 public:
  explicit Rk4(const StepConfig& c) : FlatStepper(c) {}
  const MethodInfo& info() const override { return method_info(Method::rk4); }
  void step(System& s, Engine& engine) override {
    require_frictionless(s);
    view_.n = s.n_grains;
    view_.pack(s, y_);
    auto sys = [&](const State& y, State& dydt, double) { view_.rhs(y, dydt, s, engine); ++force_evaluations; };
    stepper_.do_step(sys, y_, 0.0, config_.dt);
    finish(s, view_, y_);
  }

 private:
  FlatView view_;
  State y_;
  odeint::runge_kutta4<State> stepper_;
};

class Dopri5 final : public FlatStepper {
 public:
  Dopri5(const StepConfig& c, double tolerance)
      : FlatStepper(c), tolerance_(tolerance),
        stepper_(odeint::make_controlled(tolerance, tolerance, odeint::runge_kutta_dopri5<State>())), h_(c.dt) {}
  const MethodInfo& info() const override { return method_info(Method::dopri5); }
  void step(System& s, Engine& engine) override {
    require_frictionless(s);
    view_.n = s.n_grains;
    view_.pack(s, y_);
    auto sys = [&](const State& y, State& dydt, double) { view_.rhs(y, dydt, s, engine); ++force_evaluations; };
    const double dt = config_.dt;
    double t = 0.0;
    int trials = 0;
    // A fresh FSAL start per step: the state may have been changed from outside between steps.
    stepper_.reset();
    while (t < dt) {
      const bool last = h_ >= dt - t;
      double h = last ? dt - t : h_;
      const double h_before = h;
      if (stepper_.try_step(sys, y_, t, h) == odeint::success) {
        // Keep the controller's suggestion, except after a sub-step shortened to land on dt:
        // then only a smaller suggestion says something about the next step.
        if (!last || h < h_before) h_ = h;
        if (last) t = dt;  // land exactly on the step
      } else {
        h_ = h;
      }
      if (++trials > 100000 || !(h_ > 1e-12 * dt)) {
        view_.unpack(y_, s);
        std::ostringstream msg;
        msg << "unstable at step " << s.step << " (t = " << s.t << "): dopri5 with tolerance " << tolerance_
            << " could not find a sub-step (h = " << h_ << ") after " << trials << " trials";
        throw InstabilityError(msg.str(), s.step, s.t);
      }
    }
    finish(s, view_, y_);
  }

 private:
  double tolerance_;
  FlatView view_;
  State y_;
  odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<State>> stepper_;
  double h_;
};

// Coordinates q = [x, y, z | X, Z | X_end], momenta (per unit mass) p = [vx, vy, vz | VX, VZ | V_d].
class RknSb3a final : public Integrator {
 public:
  explicit RknSb3a(const StepConfig& c) : Integrator(c) {}
  const MethodInfo& info() const override { return method_info(Method::rkn_sb3a); }
  void step(System& s, Engine& engine) override {
    require_frictionless(s);
    const std::size_t n = s.n_grains;
    pack(s, q_, p_);
    const State* p_latest = &p_;
    double D_rate = 0.0, W_rate = 0.0;
    int stage = 0;
    // The stepper calls coor_func(p) then momentum_func(q) once per stage; the dashpot takes the
    // momentum of the latest coor_func call. The ledger's rates are summed with the stage weights b_l.
    auto coor_func = [&](const State& p, State& dqdt) { p_latest = &p; dqdt = p; };
    auto momentum_func = [&](const State& q, State& dpdt) {
      unpack(q, *p_latest, s);
      evaluate(s, engine);
      dpdt.resize(q.size());
      const double inv_m = 1.0 / s.m;
      for (std::size_t i = 0; i < n; ++i) {
        dpdt[i] = inv_m * s.p.fx[i]; dpdt[n + i] = inv_m * s.p.fy[i]; dpdt[2 * n + i] = inv_m * s.p.fz[i];
      }
      const bool plate = s.top.present;
      dpdt[3 * n] = plate ? s.top.FX / s.top.M : 0.0;
      dpdt[3 * n + 1] = plate ? s.top.FZ / s.top.M : 0.0;
      dpdt[3 * n + 2] = 0.0;
      const double b = coef_b_[std::size_t(stage++)];
      D_rate += b * s.last.P_dissipation;
      if (plate && s.k_m != 0.0) W_rate += b * s.V_d * s.k_m * (s.X_end - s.top.X);
    };
    stepper_.do_step(std::make_pair(std::ref(coor_func), std::ref(momentum_func)), std::make_pair(std::ref(q_), std::ref(p_)),
                     0.0, config_.dt);
    unpack(q_, p_, s);
    // The last stage has b = 0: its evaluation is at the final q with the final p, so the forces are current.
    sync_top_plate(s);
    s.W_drive += config_.dt * W_rate;
    finish_step(s, config_, config_.dt * D_rate);
  }

 private:
  static void pack(const System& s, State& q, State& p) {
    const std::size_t n = s.n_grains;
    q.resize(3 * n + 3); p.resize(3 * n + 3);
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = s.p.x[i]; q[n + i] = s.p.y[i]; q[2 * n + i] = s.p.z[i];
      p[i] = s.p.vx[i]; p[n + i] = s.p.vy[i]; p[2 * n + i] = s.p.vz[i];
    }
    q[3 * n] = s.top.X; q[3 * n + 1] = s.top.Z; q[3 * n + 2] = s.X_end;
    p[3 * n] = s.top.VX; p[3 * n + 1] = s.top.VZ; p[3 * n + 2] = s.V_d;
  }
  static void unpack(const State& q, const State& p, System& s) {
    const std::size_t n = s.n_grains;
    for (std::size_t i = 0; i < n; ++i) {
      s.p.x[i] = q[i]; s.p.y[i] = q[n + i]; s.p.z[i] = q[2 * n + i];
      s.p.vx[i] = p[i]; s.p.vy[i] = p[n + i]; s.p.vz[i] = p[2 * n + i];
    }
    if (s.top.present) { s.top.X = q[3 * n]; s.top.Z = q[3 * n + 1]; s.top.VX = p[3 * n]; s.top.VZ = p[3 * n + 1]; }
    s.X_end = q[3 * n + 2];
  }
  State q_, p_;
  odeint::symplectic_rkn_sb3a_mclachlan<State> stepper_;
  // The stepper's momentum weights (Boost's own table, so the two cannot disagree).
  odeint::detail::symplectic_rkn_sb3a_mclachlan::coef_b_type<double> coef_b_;
};

}  // namespace

std::unique_ptr<Integrator> make_rk4(const StepConfig& c) { return std::make_unique<Rk4>(c); }
std::unique_ptr<Integrator> make_dopri5(const StepConfig& c, double tol) { return std::make_unique<Dopri5>(c, tol); }
std::unique_ptr<Integrator> make_rkn_sb3a(const StepConfig& c) { return std::make_unique<RknSb3a>(c); }

}  // namespace granref
