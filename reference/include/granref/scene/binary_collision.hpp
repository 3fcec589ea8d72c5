#pragma once
// The collision scene: two spheres approaching head-on along a unit direction,
// no plates, no drive. The second sphere is either a grain (m_eff = m/2) or a
// fixed sphere (m_eff = m). Sphere 0 may carry a tangential velocity and a
// spin (oblique impacts). Used to measure restitution and the impulses of
// oblique impacts against analytic results (protocol/collision.hpp). Box
// large enough that no periodic image is ever near.
#include <array>

#include "granref/contact/dispatch.hpp"
#include "granref/core/system.hpp"
#include "granref/scene/scene.hpp"

namespace granref {

struct BinaryCollisionSpec {
  static constexpr SceneKind kind = SceneKind::collision;
  double k_n = 1000.0, e = 0.88, m = 1.0, d = 1.0;
  bool clamp = false;
  contact::Damping damping = contact::Damping::restitution;
  contact::Normal normal = contact::Normal::hooke;
  double mu = 0.0, kt_over_kn = 2.0 / 7.0, gamma_t = 0.0;  // friction (mu = 0: none)
  bool rolling = false;              // rolling sds (needs mu > 0), with:
  double mu_r = 0.0, k_r = 0.0, gamma_r = 0.0;             // k_r = 0: k_t
  bool against_plate = false;        // second sphere fixed (Body::fixed)
  double speed = 1.0;                // approach speed |v_n| before contact
  std::array<double, 3> direction{{1.0, 0.0, 0.0}};  // unit vector from sphere 0 to sphere 1
  double gap = 0.0;                  // initial surface gap (>= 0)
  std::array<double, 3> v_extra{{0.0, 0.0, 0.0}};  // added to sphere 0's velocity (a tangential part)
  std::array<double, 3> w0{{0.0, 0.0, 0.0}};       // sphere 0's angular velocity
};

System build(const BinaryCollisionSpec& spec);
inline System binary_collision(const BinaryCollisionSpec& spec) { return make_scene(spec); }

// The normal speed (v_1 - v_0).n of particles 0 and 1 along their line of
// centres n (negative: approaching) and their surface gap (centre distance - d).
double pair_normal_speed(const System& s, double d, double& gap);

}  // namespace granref
