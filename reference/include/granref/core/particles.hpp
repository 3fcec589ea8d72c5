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
  bottom_plate = 1, // grain of the fixed bottom plate (infinite mass)
  top_plate = 2,    // grain of the rigid top plate (moves with it, plate mass M)
};
constexpr int n_body_kinds = 3;

// Grains of one plate are rigidly bound and do not interact with each other.
constexpr bool bodies_interact(Body a, Body b) { return a == Body::grain || a != b; }

struct Particles {
  std::vector<double> x, y, z;     // positions (unwrapped in x, y)
  std::vector<double> vx, vy, vz;  // velocities
  std::vector<double> fx, fy, fz;  // contact forces from the last evaluation
  std::vector<Body> body;

  std::size_t size() const { return x.size(); }
  void add(double x0, double y0, double z0, Body b) {
    x.push_back(x0); y.push_back(y0); z.push_back(z0);
    vx.push_back(0); vy.push_back(0); vz.push_back(0);
    fx.push_back(0); fy.push_back(0); fz.push_back(0);
    body.push_back(b);
  }
};

}  // namespace granref
