#pragma once
// The cage of a rattler (paper, sec. IV: "each rattler moves in a cage of
// volume ~ (1 + 1e-3) d^3"): with every other particle that is not a rattler
// held where it is (backbone grains and plate grains), the set of positions
// the rattler's centre can take without overlapping any of them (centre
// distance >= the contact distance d), connected to where the centre is.
// Its volume v_f is the rattler's free volume; a grain that just fits its
// cage has v_f -> 0, and the space the grain's body sweeps is that of the
// sphere, pi d^3 / 6, dilated by the cage's extent (docs/protocol.md "Cages").
//
// Measured by a flood fill on a cubic grid of spacing h around the centre
// (a centre inside an overlap is first pushed out to the nearest free
// point), cells tested at their centres: v_f = (free cells reached) h^3. The grid is
// refined (h halved, each fill confined to the coarser one's bounding box)
// until the cage holds at least `min_cells` cells and the last halving moved
// v_f by under 5%; that relative change is reported as its discretisation
// error (the count converges at first order in h: the boundary cells). Other
// rattlers are not obstacles (they move). A fill that reaches the edge of
// the box of half-width `half_width` around the start is an open cage.
#include <cstddef>
#include <vector>

#include "granref/core/system.hpp"

namespace granref {

struct Cage {
  double free_volume = 0.0;  // v_f, in d^3 (0 if open)
  double rel_error = 0.0;    // |v_f(h) - v_f(2h)| / v_f(h) at the last refinement
  double h = 0.0;            // grid spacing of the last fill
  long long cells = 0;       // free cells of the last fill
  bool open = false;         // reached the edge of the search box
  bool resolved = false;     // converged as above (else h reached its floor, 0.02 d / 128)
};

Cage cage_of(const System& s, std::size_t i, const std::vector<int>& is_rattler, double half_width = 0.5,
             long long min_cells = 20000);

}  // namespace granref
