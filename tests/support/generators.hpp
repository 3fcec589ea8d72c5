#pragma once
// RapidCheck generators several property tests share.
#include <rapidcheck.h>

namespace granref::test {
// A double in [lo, hi] on a grid of 1e6 steps (shrinks towards lo).
inline rc::Gen<double> in(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1000001), [lo, hi](int k) { return lo + (hi - lo) * (k / 1e6); });
}
}  // namespace granref::test
