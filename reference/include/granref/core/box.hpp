#pragma once
// The simulation box: periodic in x and y with lengths Lx, Ly; in z open
// (bounded by the plates, not by the box: Lz = 0, every scene with plates)
// or periodic with length Lz > 0 (the homogeneous cooling gas). Positions
// are unwrapped, so every separation is reduced to its nearest periodic
// image by minimum_image().
#include <cmath>

namespace granref {

struct Box {
  double Lx = 20.0;
  double Ly = 5.0;
  double Lz = 0.0;  // > 0: periodic in z with this length; 0: open in z

  bool periodic_z() const { return Lz > 0.0; }

  // x_j - x_i -> its nearest image: dx - Lx round(dx / Lx), likewise in y,
  // and in z when periodic (the one rule of granref; the cell list finds the
  // same image once per list build with an equal, faster rounding:
  // cell_list_engine.cpp).
  void minimum_image(double& dx, double& dy, double& dz) const {
    dx -= Lx * std::round(dx / Lx);
    dy -= Ly * std::round(dy / Ly);
    if (Lz > 0.0) dz -= Lz * std::round(dz / Lz);
  }
};

}  // namespace granref
