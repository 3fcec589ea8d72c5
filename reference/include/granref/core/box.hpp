#pragma once
// The simulation box: periodic in x and y with lengths Lx, Ly; in z open
// (bounded by the plates, not by the box: Lz = 0, every scene with plates)
// or periodic with length Lz > 0 (the homogeneous cooling gas). Its periodic
// range along an axis is [lo, lo + L): granref's scenes have lo = 0, a
// state imported from LAMMPS keeps the data file's xlo, ylo (zlo). Positions
// are unwrapped, so every separation is reduced to its nearest periodic image
// by minimum_image(), and a position is brought into the range by wrap().
#include <cmath>

namespace granref {

struct Box {
  double Lx = 20.0;
  double Ly = 5.0;
  double Lz = 0.0;  // > 0: periodic in z with this length; 0: open in z
  double xlo = 0.0, ylo = 0.0, zlo = 0.0;  // the periodic ranges' lower ends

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

  // The number of box lengths by which a coordinate lies beyond the periodic
  // range (LAMMPS' image flag), and the coordinate brought into [lo, lo + L):
  // axis 0, 1, 2 = x, y, z; along an open z the image is 0 and z is unchanged.
  double image(double v, int axis) const {
    const double L = length(axis);
    return L > 0.0 ? std::floor((v - low(axis)) / L) : 0.0;
  }
  double wrap(double v, int axis) const {
    const double L = length(axis), lo = low(axis);
    return L > 0.0 ? lo + ((v - lo) - L * std::floor((v - lo) / L)) : v;
  }
  double length(int axis) const { return axis == 0 ? Lx : axis == 1 ? Ly : Lz; }
  double low(int axis) const { return axis == 0 ? xlo : axis == 1 ? ylo : zlo; }
};

}  // namespace granref
