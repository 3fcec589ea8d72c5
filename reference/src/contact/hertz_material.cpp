#include "granref/contact/hertz_material.hpp"

#include <cmath>

namespace granref::contact {

double tsuji_restitution(double alpha, bool clamp) {
  // x'' = -x^(3/2) - alpha x^(1/4) x' from x = 0, x' = 1 (hertz_material.hpp):
  // classical Runge-Kutta. The undamped contact lasts 2 * 1.4716 / 1 = 2.94
  // (hertz.hpp's 2.943 delta_max / v with delta_max = (5/4)^(2/5)); 20000
  // steps over [0, 4] resolve it to far below 1e-9 (fourth order).
  auto accel = [alpha](double x, double v) {
    const double xp = x > 0.0 ? x : 0.0;
    return -xp * std::sqrt(xp) - alpha * std::sqrt(std::sqrt(xp)) * v;
  };
  const double h = 4.0 / 20000.0;
  double x = 0.0, v = 1.0;
  for (int k = 0; k < 40000; ++k) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double x1 = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double v1 = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    // The end: x back to 0 (unclamped), or the force x^(3/2) + alpha x^(1/4) v
    // back to 0 (clamped: it would turn attractive); found by linear
    // interpolation within the step (the step's error there is O(h^2) in v,
    // 1e-8 at this h, below the fit's own 1e-3).
    auto force = [&](double xx, double vv) { return xx * std::sqrt(xx) + alpha * std::sqrt(std::sqrt(xx)) * vv; };
    if (k > 0 && (x1 <= 0.0 || (clamp && force(x1, v1) <= 0.0))) {
      const double g0 = clamp ? force(x, v) : x, g1 = clamp ? force(x1 > 0.0 ? x1 : 0.0, v1) : x1;
      const double s = g0 / (g0 - g1);
      return -(v + s * (v1 - v));
    }
    x = x1;
    v = v1;
  }
  return std::nan("");  // not ended within the window: alpha is too large for a rebound
}

}  // namespace granref::contact
