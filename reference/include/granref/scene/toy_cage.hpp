#pragma once
// The toy model's scene (docs/analysis.md "The toy model"): one rattler in a
// cage, and nothing else (no plates, no pressure, no spring).
//  - dimension 1: the rattler between two fixed spheres on the z axis at
//    +-(d + gap/2) (free travel gap towards each);
//  - dimension 3: its 12 FCC neighbours at distance d + gap, fixed, or grains
//    (soft = true) that protocol/toy.hpp tethers to their sites.
// The rattler (particle 0) starts at the centre with speed v0 in a direction
// drawn from seed (along z in 1D). The law is the paper's (restitution e at
// impact speed v0) with, for eps > 0, the power dashpot of
// contact/power_dashpot.hpp (loss per collision ~ K^(1+eps)).
#include <array>
#include <cstdint>
#include <vector>

#include "granref/core/system.hpp"
#include "granref/scene/scene.hpp"

namespace granref {

struct ToyCageSpec {
  static constexpr SceneKind kind = SceneKind::toy;
  int dimension = 3;   // 1 or 3
  double gap = 0.05;   // free travel, in d
  double v0 = 0.1;
  double e = 0.88;
  double eps = 0.0;    // imposed epsilon: dashpot exponent 2 eps
  double k_n = 1000.0;
  bool soft = false;
  std::uint64_t seed = 1;
};

// The cage grains' sites (particles 1, 2, ... in order).
std::vector<std::array<double, 3>> toy_cage_sites(const ToyCageSpec& spec);

// Throws std::invalid_argument for a dimension other than 1 or 3, gap or
// v0 <= 0, e outside (0, 1], eps outside [0, 1], or a soft cage in 1D.
System build(const ToyCageSpec& spec);
inline System toy_cage(const ToyCageSpec& spec) { return make_scene(spec); }

}  // namespace granref
