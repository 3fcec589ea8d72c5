#pragma once
// The tolerances several tests share, with their derivations; a tolerance one
// test uses is derived beside its assertion. Change one only with a new
// derivation, never to get green.
#include <cmath>
#include <limits>

namespace granref::test {

constexpr double eps = std::numeric_limits<double>::epsilon();

// Engines agree on forces. Each component is a sum of at most ~12 contact
// terms (a sphere's kissing number) of magnitude <= F_max, accumulated in a
// different order by the two engines: the round-off difference is bounded by
// ~2 * 12 * eps * F_max ~ 5e-15 F_max. We require 1e-12 relative to the
// largest pair force in the configuration (the bound granref holds engines to, 200x the
// round-off estimate), which is also the absolute floor for components that
// cancel to ~0.
constexpr double force_rel_tol = 1e-12;

// Velocity-Verlet order bands. The measured order is log2(err(dt)/err(dt/2)).
// Contact onsets at a kink of the force (delta = 0) and the phase of the step
// grid add a bounded jitter; we accept +-0.25 around the theoretical order
// with phase-averaged errors (the jitter measured with 16 phases is < 0.1).
constexpr double order_band = 0.25;

}  // namespace granref::test
