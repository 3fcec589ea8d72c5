#pragma once
// Random grain velocities and spins: a state that is not at rest, for tests
// and for comparing codes on a moving, colliding, sliding packing (granref
// export-lammps --agitate). Normal components of rms v_rms and w_rms, drawn
// from Philox stream `stream` of `seed` (three per grain for v, then three for w).
#include <cstdint>

#include "granref/core/random.hpp"
#include "granref/core/system.hpp"

namespace granref {

inline void agitate_grains(System& s, std::uint64_t seed, std::uint64_t stream, double v_rms, double w_rms = 0.0) {
  Rng rng(seed, stream);
  for (std::size_t i = 0; i < s.n_grains; ++i) {
    s.p.vx[i] = v_rms * rng.normal(); s.p.vy[i] = v_rms * rng.normal(); s.p.vz[i] = v_rms * rng.normal();
    if (w_rms > 0.0) {
      s.p.wx[i] = w_rms * rng.normal(); s.p.wy[i] = w_rms * rng.normal(); s.p.wz[i] = w_rms * rng.normal();
    }
  }
}

}  // namespace granref
