#pragma once
// Particle state as a structure of arrays. Every particle is a sphere of
// diameter d; what it belongs to (its Body) decides its mass and whom it
// interacts with. Positions are unwrapped: x and y may leave [0, L) and the
// engines apply the periodic images themselves.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace granref {

enum class Body : std::uint8_t {
  grain = 0,        // mobile grain, mass m
  fixed = 1,        // immovable sphere (infinite mass): the grains of the stick-slip scene's
                    // bottom plate, a collision's wall, the toy's rigid cage
  top_plate = 2,    // grain of the rigid top plate (moves with it, plate mass M)
};
constexpr int n_body_kinds = 3;
// Each body kind's name, indexed by int(Body) (outputs and metadata).
constexpr const char* body_name(Body b) {
  return b == Body::grain ? "grain" : b == Body::fixed ? "fixed" : "top_plate";
}

// Grains of one plate are rigidly bound and do not interact with each other.
constexpr bool bodies_interact(Body a, Body b) { return a == Body::grain || a != b; }

struct Particles {
  std::vector<double> x, y, z;     // positions (unwrapped in x, y)
  std::vector<double> vx, vy, vz;  // velocities
  std::vector<double> fx, fy, fz;  // contact forces from the last evaluation
  // Rotation (docs/model.md "Friction"): angular velocities and the contact
  // torques of the last evaluation. Only grains rotate; plate members keep
  // w = 0. Without friction nothing writes them and they stay zero.
  std::vector<double> wx, wy, wz;
  std::vector<double> tx, ty, tz;
  std::vector<Body> body;
  // Per-particle sizes (ContactModel::sizes): each particle's radius and, for
  // a grain, its mass (others': by body kind); empty when every sphere has
  // the scene's diameter d and every grain its mass m.
  std::vector<double> radius, mass;
  // Each particle's material (hertz_material: ContactModel::materials); empty: all 0.
  std::vector<std::uint8_t> material;

  std::size_t size() const { return x.size(); }
  void add(double x0, double y0, double z0, Body b) {
    x.push_back(x0); y.push_back(y0); z.push_back(z0);
    vx.push_back(0); vy.push_back(0); vz.push_back(0);
    fx.push_back(0); fy.push_back(0); fz.push_back(0);
    wx.push_back(0); wy.push_back(0); wz.push_back(0);
    tx.push_back(0); ty.push_back(0); tz.push_back(0);
    body.push_back(b);
  }
};

// Moment of inertia of a solid sphere of mass m and diameter d: (2/5) m (d/2)^2.
constexpr double sphere_inertia(double m, double d) { return 0.1 * m * d * d; }

}  // namespace granref
