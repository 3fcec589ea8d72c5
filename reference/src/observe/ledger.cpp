#include "granref/observe/ledger.hpp"

namespace granref {

double kinetic_energy_grains(const System& s) {
  double k = 0.0;
  if (own_sizes(s)) {  // each grain's own mass
    for (std::size_t i = 0; i < s.n_grains; ++i)
      k += s.p.mass[i] * (s.p.vx[i] * s.p.vx[i] + s.p.vy[i] * s.p.vy[i] + s.p.vz[i] * s.p.vz[i]);
    return 0.5 * k;
  }
  for (std::size_t i = 0; i < s.n_grains; ++i)
    k += s.p.vx[i] * s.p.vx[i] + s.p.vy[i] * s.p.vy[i] + s.p.vz[i] * s.p.vz[i];
  return 0.5 * s.m * k;
}

double rotational_energy_grains(const System& s) {
  double k = 0.0;
  if (own_sizes(s)) {
    for (std::size_t i = 0; i < s.n_grains; ++i)
      k += inertia_of(s, i) * (s.p.wx[i] * s.p.wx[i] + s.p.wy[i] * s.p.wy[i] + s.p.wz[i] * s.p.wz[i]);
    return 0.5 * k;
  }
  for (std::size_t i = 0; i < s.n_grains; ++i)
    k += s.p.wx[i] * s.p.wx[i] + s.p.wy[i] * s.p.wy[i] + s.p.wz[i] * s.p.wz[i];
  return 0.5 * sphere_inertia(s.m, s.contact.d) * k;
}

Ledger ledger(const System& s) {
  Ledger l;
  l.K_grains = kinetic_energy_grains(s);
  l.K_rot = rotational_energy_grains(s);
  if (s.top.present) {
    l.K_plate = 0.5 * s.top.M * (s.top.VX * s.top.VX + s.top.VZ * s.top.VZ);
    const double stretch = s.top.X - s.X_end;
    l.U_spring = 0.5 * s.k_m * stretch * stretch;
    l.U_pressure = s.pressure_force * s.top.Z;
  }
  l.U_elastic = s.last.U_elastic;
  l.U_t = s.last.U_tangential;
  l.D = s.D;
  l.D_n = s.D_normal;
  l.D_t = s.D_tangential;
  l.D_slide = s.D_slide;
  l.W_drive = s.W_drive;
  l.D_r = s.D_rolling;
  l.E_total = l.K_grains + l.K_rot + l.K_plate + l.U_elastic + l.U_t + l.U_spring + l.U_pressure + l.D - l.W_drive;
  if (s.contact.rolling_on()) {  // added only with a rolling model: without one the total is as it was
    l.U_r = s.last.U_rolling;
    l.E_total += l.U_r;
  }
  if (gravity_on(s)) {  // likewise with gravity
    l.U_gravity = gravity_potential(s);
    l.E_total += l.U_gravity;
  }
  l.residual = l.E_total - s.E0;
  return l;
}

void reset_ledger(System& s) {
  s.D = s.D_normal = s.D_tangential = s.D_slide = s.D_rolling = 0.0;
  s.W_drive = 0.0;
  s.E0 = 0.0;
  s.E0 = ledger(s).E_total;
}

}  // namespace granref
