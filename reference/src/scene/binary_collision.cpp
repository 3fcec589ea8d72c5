#include "granref/contact/dispatch.hpp"
#include "granref/scene/binary_collision.hpp"

#include <cmath>

namespace granref {

System build(const BinaryCollisionSpec& sp) {
  System s;
  s.box = Box{40.0, 40.0};
  s.m = sp.m;
  s.contact = contact::make_model(sp.d, sp.k_n, sp.e, sp.clamp, {1.0 / sp.m, 0.0, 0.0}, sp.damping)
                  .with_friction(sp.mu, sp.kt_over_kn, sp.gamma_t);
  s.contact.normal = sp.normal;
  if (sp.rolling) s.contact.with_rolling(sp.mu_r, sp.k_r, sp.gamma_r);
  s.contact.check();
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
  s.p.vx[0] += sp.v_extra[0]; s.p.vy[0] += sp.v_extra[1]; s.p.vz[0] += sp.v_extra[2];
  s.p.wx[0] = sp.w0[0]; s.p.wy[0] = sp.w0[1]; s.p.wz[0] = sp.w0[2];
  return s;
}

double pair_normal_speed(const System& s, double d, double& gap) {
  const double nx = s.p.x[1] - s.p.x[0], ny = s.p.y[1] - s.p.y[0], nz = s.p.z[1] - s.p.z[0];
  const double r = std::sqrt(nx * nx + ny * ny + nz * nz);
  gap = r - d;
  return ((s.p.vx[1] - s.p.vx[0]) * nx + (s.p.vy[1] - s.p.vy[0]) * ny + (s.p.vz[1] - s.p.vz[0]) * nz) / r;
}

}  // namespace granref
