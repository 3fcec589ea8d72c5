#pragma once
// A larger scene from a small one: the state tiled periodically nx x ny times
// in x and y, a box of nx Lx by ny Ly at the same density, pressure and mass
// per plate grain. A tile of a packing at rest is at rest (every copy has the
// neighbourhood of its original), so a large jammed scene is had without
// preparing it: at N = 64000 the preparation does not come to rest within
// an hour here (docs/performance.md). The copies are identical until rounding
// differences (positions differ by multiples of L) and chaos make them part.
//
// Every particle is copied at (x + a Lx, y + b Ly), a < nx, b < ny, with its
// velocity; the copies are laid out range by range (all grains, all bottom-
// plate grains, all top-plate grains), tile after tile within each range. The
// top plate stays one rigid body with the same X, Z and velocity, its member
// offsets shifted with their copies, its mass scaled. The spring k_m and its
// stretch are left as they are. Forces are not copied: evaluate them, and
// restart the ledger, before stepping (granref tile does both). The contact
// table is the original's: re-derive it from tile_params (the plate's mass,
// hence grain-plate m_eff, changed). A state with contact histories is
// refused (their pairs would need re-keying across the faces).
#include "granref/core/params.hpp"
#include "granref/core/system.hpp"

namespace granref {

// Throw std::invalid_argument for nx or ny < 1.
System tile_system(const System& s, int nx, int ny);
// P with N, Lx, Ly and top_plate_mass scaled by the tiling.
Params tile_params(const Params& P, int nx, int ny);

}  // namespace granref
