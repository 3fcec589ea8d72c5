#pragma once
// Rough plates: Lx*Ly*plate_density grains of diameter d at random x-y
// positions with random z shifts s in [0, roughness] (paper, docs/model.md).
//
// Tightness (docs/model.md decision): a mobile grain can cross the plate only by
// crossing the plane z = roughness/2 (the middle of the shifts). A plate grain
// with shift s blocks, in that plane, the disc of radius
//   r(s) = sqrt(h^2 - (s - roughness/2)^2),   h = d - block_overlap,
// inside which a grain centre overlaps it by at least block_overlap. If these
// discs cover the whole periodic plane, every crossing overlaps some plate
// grain by >= block_overlap >= integrate.max_overlap, which the instability
// guard never lets happen: no run can ever move a grain through a plate.
// The generator starts from a jittered lattice and randomises it by Monte
// Carlo moves that keep the plane covered (checked on a grid, with the grid's
// half-diagonal as safety margin).
#include <cstdint>
#include <vector>

namespace granref {

struct PlateLayout {
  std::vector<double> x, y;  // positions in [0, Lx) x [0, Ly)
  std::vector<double> s;     // z shifts in [0, roughness]
};

struct PlateSpec {
  double Lx = 20, Ly = 5, d = 1, density = 1, roughness = 0.5, block_overlap = 0.1;
  std::uint64_t seed = 1, stream = 0;
};

// Throws std::invalid_argument if no tight plate exists for the spec.
PlateLayout make_tight_plate(const PlateSpec& spec);

// Smallest covering margin over the plane, checked on a grid of spacing g:
// min over grid points of (max over plate grains of r(s) - distance) - g/sqrt(2).
// >= 0 proves the continuous plane is covered.
double plate_covering_margin(const PlateLayout& plate, const PlateSpec& spec, double g = 0.05);

}  // namespace granref
