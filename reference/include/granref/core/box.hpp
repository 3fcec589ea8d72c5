#pragma once
// The simulation box: periodic in x and y with lengths Lx, Ly; open in z
// (bounded by the plates, not by the box). Positions are unwrapped, so every
// separation is reduced to its nearest periodic image by minimum_image().
#include <cmath>

namespace granref {

struct Box {
  double Lx = 20.0;
  double Ly = 5.0;

  // x_j - x_i -> its nearest image in x and y: dx - Lx round(dx / Lx) (the
  // one rule of granref; the cell list finds the same image once per list
  // build with an equal, faster rounding: cell_list_engine.cpp).
  void minimum_image(double& dx, double& dy) const {
    dx -= Lx * std::round(dx / Lx);
    dy -= Ly * std::round(dy / Ly);
  }
};

}  // namespace granref
