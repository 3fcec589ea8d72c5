#pragma once
// One particle's force or torque sum in a Particles' x, y, z arrays: the
// target the laws' sign rule (on_i, on_j) adds to, for the reference engine
// and the walls (the cell list sums into its own blocks).
#include <cstddef>

#include "granref/core/particles.hpp"

namespace granref {

struct ArraySum {
  struct V { double x, y, z; };
  static V pack(double a, double b, double c) { return {a, b, c}; }
  double& x;
  double& y;
  double& z;
  void add(const V& v) { x += v.x; y += v.y; z += v.z; }
  void sub(const V& v) { x -= v.x; y -= v.y; z -= v.z; }
};
inline ArraySum force_of(Particles& p, std::size_t i) { return {p.fx[i], p.fy[i], p.fz[i]}; }
inline ArraySum torque_of(Particles& p, std::size_t i) { return {p.tx[i], p.ty[i], p.tz[i]}; }

}  // namespace granref
