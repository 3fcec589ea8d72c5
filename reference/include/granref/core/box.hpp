#pragma once
// The simulation box: periodic in x and y with lengths Lx, Ly; open in z
// (bounded by the plates, not by the box).
namespace granref {

struct Box {
  double Lx = 20.0;
  double Ly = 5.0;
};

}  // namespace granref
