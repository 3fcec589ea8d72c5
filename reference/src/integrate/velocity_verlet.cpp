#include "granref/integrate/velocity_verlet.hpp"

#include <cmath>
#include <sstream>

#include "granref/contact/spring_dashpot.hpp"
#include "granref/engine/walls.hpp"

namespace granref {

// The top plate's total force: contacts on its members, the drive spring
// (rest length 0 along x, F = -k_m (X - X_end)) and the pressure (-p Lx Ly along z).
static void assemble_top_plate_force(System& s) {
  TopPlate& T = s.top;
  if (!T.present) return;
  double fx = 0.0, fz = 0.0;
  for (std::size_t i = T.begin; i < T.end; ++i) { fx += s.p.fx[i]; fz += s.p.fz[i]; }
  T.FX_contact = fx;
  T.FZ_contact = fz;
  T.FX = fx - s.k_m * (T.X - s.X_end);
  T.FZ = fz - s.pressure_force;
}

void evaluate_forces(System& s, Engine& engine, double dt_history) {
  sync_top_plate(s);
  // The trial histories of this evaluation; kept as the state's only when the
  // history advances (one accepted step), else dropped (an observation).
  thread_local ContactHistory next;
  s.last = engine.compute_forces(s.p, s.history, next, dt_history);
  if (dt_history > 0.0) std::swap(s.history, next);
  if (!s.walls.empty()) {  // the walls' contacts after the pairs' (engine/walls.hpp), their totals added
    thread_local ContactHistory next_walls;
    s.last.add(wall_forces(s.p, s.n_grains, s.walls, s.contact, s.wall_history, next_walls, dt_history));
    if (dt_history > 0.0) std::swap(s.wall_history, next_walls);
  }
  if (gravity_on(s))  // a body force on the grains, m g (as LAMMPS' fix gravity adds it to f)
    for (std::size_t i = 0; i < s.n_grains; ++i) {
      const double m = mass_of(s, i);
      s.p.fx[i] += m * s.gravity[0];
      s.p.fy[i] += m * s.gravity[1];
      s.p.fz[i] += m * s.gravity[2];
    }
  if (s.external_forces) s.external_forces(s);
  assemble_top_plate_force(s);
}


namespace {
// v += h F/m (and w += h tau/I with friction) for the grains and the top
// plate; with kPower also the contacts' power F.v (+ tau.w) at the velocities
// before the kick, summed in the same pass.
template <bool kPower>
double kick_pass(System& s, double h) {
  Particles& p = s.p;
  double P = 0.0;
  auto power = [&](std::size_t i) { return p.fx[i] * p.vx[i] + p.fy[i] * p.vy[i] + p.fz[i] * p.vz[i]; };
  auto spin_power = [&](std::size_t i) { return p.tx[i] * p.wx[i] + p.ty[i] * p.wy[i] + p.tz[i] * p.wz[i]; };
  // v += c F, w += c_rot tau, with c = h / m and c_rot = h / I: one each for
  // equal grains, per grain for grains of their own sizes (two loops: the
  // first's arithmetic is that of equal grains whatever the second does).
  auto kick_grain = [&](std::size_t i, double c) {
    if (kPower) P += power(i);
    p.vx[i] += c * p.fx[i];
    p.vy[i] += c * p.fy[i];
    p.vz[i] += c * p.fz[i];
  };
  auto kick_spin = [&](std::size_t i, double c_rot) {  // solid spheres: w += h tau / I (nve/sphere in LAMMPS)
    if (kPower) P += spin_power(i);
    p.wx[i] += c_rot * p.tx[i];
    p.wy[i] += c_rot * p.ty[i];
    p.wz[i] += c_rot * p.tz[i];
  };
  if (!own_sizes(s)) {
    const double c = h / s.m;
    for (std::size_t i = 0; i < s.n_grains; ++i) kick_grain(i, c);
    if (s.contact.friction()) {
      const double c_rot = h / sphere_inertia(s.m, s.contact.d);
      for (std::size_t i = 0; i < s.n_grains; ++i) kick_spin(i, c_rot);
    }
  } else {
    for (std::size_t i = 0; i < s.n_grains; ++i) kick_grain(i, h / p.mass[i]);
    if (s.contact.friction())
      for (std::size_t i = 0; i < s.n_grains; ++i) kick_spin(i, h / inertia_of(s, i));
  }
  if (s.top.present) {
    auto plate_power = [&] { return s.top.FX_contact * s.top.VX + s.top.FZ_contact * s.top.VZ; };
    if (kPower) P += plate_power();
    s.top.VX += h / s.top.M * s.top.FX;
    s.top.VZ += h / s.top.M * s.top.FZ;
  }
  return P;
}
}  // namespace

void kick(System& s, double h) { kick_pass<false>(s, h); }

namespace {
// x += h v for the grains, the top plate and the spring end; W_drive by the
// trapezoid over the drift. With kPower also the contacts' power F.v (+ tau.w)
// at the (unchanged) velocities, summed in the same pass.
template <bool kPower>
double drift_pass(System& s, double h) {
  Particles& p = s.p;
  double P = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    if (kPower) P += p.fx[i] * p.vx[i] + p.fy[i] * p.vy[i] + p.fz[i] * p.vz[i];
    p.x[i] += h * p.vx[i];
    p.y[i] += h * p.vy[i];
    p.z[i] += h * p.vz[i];
  }
  if (kPower && s.contact.friction())
    for (std::size_t i = 0; i < s.n_grains; ++i) P += p.tx[i] * p.wx[i] + p.ty[i] * p.wy[i] + p.tz[i] * p.wz[i];
  const double X_before = s.top.X, end_before = s.X_end;
  if (s.top.present) {
    if (kPower) P += s.top.FX_contact * s.top.VX + s.top.FZ_contact * s.top.VZ;
    s.top.X += h * s.top.VX;
    s.top.Z += h * s.top.VZ;
  }
  s.X_end += h * s.V_d;
  // Power of the spring end: its force on the spring, k_m (X_end - X), times V_d.
  if (s.top.present && s.k_m != 0.0 && s.V_d != 0.0)
    s.W_drive += h * s.V_d * s.k_m * 0.5 * ((end_before - X_before) + (s.X_end - s.top.X));
  return P;
}
}  // namespace

void drift(System& s, double h) { drift_pass<false>(s, h); }

void advance_clock(System& s, double dt) {
  // t = t_origin + (step - step_origin) dt: no round-off accumulation in t. A
  // state that arrives with another dt (a checkpoint run on at a finer step)
  // starts a new origin, so that the clock does not jump.
  if (s.t_origin + double(s.step - s.step_origin) * dt != s.t) {
    s.t_origin = s.t;
    s.step_origin = s.step;
  }
  s.step += 1;
  s.t = s.t_origin + double(s.step - s.step_origin) * dt;
}

void accumulate_dissipation_rates(System& s, double dt) {
  s.D_normal += dt * s.last.P_dissipation;
  s.D_tangential += dt * s.last.P_tangential;
  s.D_slide += s.last.E_slide;
  if (s.contact.rolling_on()) s.D_rolling += dt * s.last.P_rolling + s.last.E_slide_rolling;
}

void velocity_verlet_step(System& s, Engine& engine, const StepConfig& config) {
  const double dt = config.dt;
  // the contacts' stored energy: normal and tangential springs, and the rolling
  // springs with a rolling model (added only then, so that without one the sums are as they were)
  // (and with gravity its potential -sum m g.x: the body force is in p.f, so
  // its work in the trapezoid below is taken back here, exactly for a linear
  // potential, and D stays the contacts' own)
  auto stored = [&] {
    const double U = s.last.U_elastic + s.last.U_tangential;
    const double U_r = s.contact.rolling_on() ? U + s.last.U_rolling : U;
    return gravity_on(s) ? U_r + gravity_potential(s) : U_r;
  };
  const double U0 = stored();
  kick(s, 0.5 * dt);
  const double P0 = drift_pass<true>(s, dt);  // F(t) . v(t + dt/2), read as the drift reads v
  evaluate_forces(s, engine, dt);  // members get the half-step plate velocity for their dashpots
  const double P1 = kick_pass<true>(s, 0.5 * dt);  // F(t + dt) . v(t + dt/2), before the kick
  // The contacts' work over the step's displacement x(t+dt) - x(t) = v(t+dt/2) dt
  // by the trapezoid (F(t) + F(t+dt))/2, less what their elastic energy gained.
  s.D += -0.5 * dt * (P0 + P1) - (stored() - U0);
  accumulate_dissipation_rates(s, dt);
  finish_step(s, config);
}

void finish_step(System& s, const StepConfig& config) {
  advance_clock(s, config.dt);
  check_stability(s, config);
}

void finish_step(System& s, const StepConfig& config, double dissipated) {
  s.D += dissipated;
  s.D_normal += dissipated;
  finish_step(s, config);
}

void check_stability(const System& s, const StepConfig& config) {
  const Particles& p = s.p;
  double sum = s.last.U_elastic + s.last.P_dissipation + s.top.X + s.top.Z + s.top.VX + s.top.VZ;
  for (std::size_t i = 0; i < s.n_grains; ++i) sum += p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i];
  if (s.contact.friction())
    for (std::size_t i = 0; i < s.n_grains; ++i) sum += p.wx[i] + p.wy[i] + p.wz[i];
  const bool finite = std::isfinite(sum);
  const bool overlap_ok = s.last.max_overlap <= config.max_overlap;
  if (finite && overlap_ok) return;

  const auto& tab = s.contact;
  const double t_c = contact::contact_time(tab.k_n, tab.eta_grain_grain(), tab.m_eff_grain_grain());
  std::ostringstream msg;
  msg << "unstable at step " << s.step << " (t = " << s.t << "): ";
  if (!finite)
    msg << "a position, velocity or energy is not finite (NaN or inf)";
  else
    msg << "overlap " << s.last.max_overlap << " d exceeds the bound integrate.max_overlap = "
        << config.max_overlap << " d";
  // Velocity Verlet's accuracy needs ~10 steps per contact; at twice that dt
  // is not what failed when an overlap passes the bound: the contacts are too
  // soft for it at their load.
  const double steps_per_contact = t_c / config.dt;
  if (finite && steps_per_contact >= kAmpleStepsPerContact)
    msg << ". Likely cause: the contacts are too soft for the bound, not dt (dt = " << config.dt
        << " resolves the grain-grain contact, t_c = " << t_c << ", in " << steps_per_contact
        << " steps): at k_n = " << tab.k_n << " the load presses grains deeper than integrate.max_overlap; raise it "
        << "(and scene.plate_block_overlap, which must be at least as large), or stiffen the contacts.";
  else
    msg << ". Likely cause: dt = " << config.dt << " is too large for k_n = " << tab.k_n
        << " (grain-grain contact time t_c = " << t_c << ", " << steps_per_contact
        << " steps per contact; keep at least ~10), or grains were placed overlapping.";
  throw InstabilityError(msg.str(), s.step, s.t);
}

}  // namespace granref
