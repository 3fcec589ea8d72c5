#include "granref/scene/scene.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace granref {

void check_scene_state(const System& s, SceneKind kind) {
  auto fail = [&](const std::string& why) {
    throw std::logic_error(fmt::format("scene '{}' built an invalid state: {}", scene_name(kind), why));
  };
  const Particles& p = s.p;
  const std::size_t n = p.size();
  for (const auto* v : {&p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz, &p.wx, &p.wy, &p.wz, &p.tx, &p.ty,
                        &p.tz})
    if (v->size() != n) fail("particle arrays of different lengths");
  if (p.body.size() != n) fail("particle arrays of different lengths");
  if (s.n_grains > s.bottom_begin || s.bottom_begin > s.bottom_end || s.bottom_end > n)
    fail(fmt::format("ranges grains [0, {}), fixed [{}, {}) out of order for {} particles", s.n_grains,
                     s.bottom_begin, s.bottom_end, n));
  for (std::size_t i = 0; i < s.n_grains; ++i)
    if (p.body[i] != Body::grain) fail(fmt::format("particle {} in the grain range is no grain", i));
  if (s.top.present) {
    if (s.top.begin < s.bottom_end || s.top.begin > s.top.end || s.top.end > n)
      fail("the top plate's member range is outside the particles after the fixed ones");
    if (s.top.ox.size() != s.top.end - s.top.begin) fail("the top plate's offsets do not match its members");
    if (!(s.top.M > 0.0)) fail("the top plate has no positive mass");
  }
  if (!(s.box.Lx > 0.0 && s.box.Ly > 0.0 && s.box.Lz >= 0.0)) fail("the box needs Lx, Ly > 0 and Lz >= 0");
  if (!(s.contact.d > 0.0 && s.contact.k_n > 0.0)) fail("the contact table needs d > 0 and k_n > 0");
  if (!(s.m > 0.0)) fail("the grain mass must be > 0");
  const bool own = s.contact.sizes == contact::Sizes::per_particle;
  if (own != !p.radius.empty() || (own && (p.radius.size() != n || p.mass.size() != n)) || (!own && !p.mass.empty()))
    fail("per-particle sizes need a radius and a mass for every particle, and the contact table's sizes per_particle");
  if (s.contact.n_materials > 1 && p.material.size() != n)
    fail("a contact table of several materials needs every particle's material");
  for (std::uint8_t m : p.material)
    if (int(m) >= std::max(1, s.contact.n_materials)) fail(fmt::format("a particle's material {} is not one of the table's", int(m)));
  if (own)
    for (std::size_t i = 0; i < n; ++i)
      if (!(p.radius[i] > 0.0 && p.mass[i] > 0.0 && 2.0 * p.radius[i] <= s.contact.reach))
        fail(fmt::format("particle {}: radius {} and mass {} must be > 0, the diameter at most the reach {}", i,
                         p.radius[i], p.mass[i], s.contact.reach));
}

}  // namespace granref
