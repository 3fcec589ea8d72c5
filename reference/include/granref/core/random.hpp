#pragma once
// Counter-based random numbers (Random123 Philox4x64): the value drawn is a
// pure function of (seed, stream, counter), so a stream's whole state is two
// integers and any run can be reproduced or resumed bitwise.
#include <Random123/philox.h>
#include <cmath>
#include <cstdint>

namespace granref {

// Every random stream granref draws from, in one place: a stream id is part of
// each result's identity (changing one changes every run that uses it), and no
// two uses may share one. Tests pick their own ids above 10000.
namespace rng_stream {
constexpr std::uint64_t grain_placement = 1;     // scene/stick_slip.cpp: initial grain positions
constexpr std::uint64_t toy_start = 11;          // protocol/toy.cpp: the rattler's initial velocity
constexpr std::uint64_t export_agitation = 90;   // validate/tools.cpp: export-lammps --agitate
constexpr std::uint64_t cooling_placement = 100; // scene/cooling.cpp: the gas's positions
constexpr std::uint64_t cooling_velocities = 101; // scene/cooling.cpp: the gas's velocities
constexpr std::uint64_t plate_roughness = 1000;  // scene/plate.cpp: + the plate's own index (0 bottom, 1 top)
}  // namespace rng_stream

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream) : key_{{seed, stream}} {}
  // Uniform double in [0, 1) with 53 random bits.
  double uniform() {
    if (used_ == 4) refill();
    return static_cast<double>(block_[used_++] >> 11) * 0x1.0p-53;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal by Box-Muller (two uniforms per call; simple and exact enough).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  std::uint64_t counter() const { return counter_; }

 private:
  void refill() {
    r123::Philox4x64::ctr_type c{{counter_++, 0, 0, 0}};
    const auto r = r123::Philox4x64()(c, key_);
    for (int k = 0; k < 4; ++k) block_[k] = r.v[k];
    used_ = 0;
  }
  r123::Philox4x64::key_type key_;
  std::uint64_t counter_ = 0;
  std::uint64_t block_[4] = {0, 0, 0, 0};
  int used_ = 4;
};

}  // namespace granref
