#include "granref/contact/hertz_material.hpp"

#include <algorithm>
#include <cmath>

namespace granref::contact {

TsujiCollision tsuji_collision(double alpha, bool clamp) {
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
  TsujiCollision out;
  out.e = out.x_max = out.s_max = out.s_c = std::nan("");
  for (int k = 0; k < 40000; ++k) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double x1 = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double v1 = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (v > 0.0 && v1 <= 0.0) {
      // the deepest point inside this step: x' crosses 0 at the fraction f
      // (linear in x', whose curvature over one step is O(h^2) of it); x there
      // by the cubic Hermite through both ends
      const double f = v / (v - v1);
      const double h00 = 2 * f * f * f - 3 * f * f + 1, h10 = f * f * f - 2 * f * f + f;
      const double h01 = -2 * f * f * f + 3 * f * f, h11 = f * f * f - f * f;
      out.x_max = h00 * x + h10 * h * v + h01 * x1 + h11 * h * v1;
      out.s_max = (double(k) + f) * h;
    }
    // The end: x back to 0 (unclamped), or the force x^(3/2) + alpha x^(1/4) v
    // back to 0 (clamped: it would turn attractive); found by linear
    // interpolation within the step (the step's error there is O(h^2) in v,
    // 1e-8 at this h, below the fit's own 1e-3).
    auto force = [&](double xx, double vv) { return xx * std::sqrt(xx) + alpha * std::sqrt(std::sqrt(xx)) * vv; };
    // (Without a dashpot the force x^(3/2) ends with x: the clamp changes nothing.)
    const bool by_force = clamp && alpha > 0.0;
    if (k > 0 && (x1 <= 0.0 || (by_force && force(x1, v1) <= 0.0))) {
      const double g0 = by_force ? force(x, v) : x, g1 = by_force ? force(x1 > 0.0 ? x1 : 0.0, v1) : x1;
      const double s = g0 / (g0 - g1);
      out.e = -(v + s * (v1 - v));
      // until the overlap is gone: with clamp the force ends first, at the
      // overlap x_end, and the spheres fly apart freely from there
      const double x_end = by_force ? std::max(x + s * (x1 - x), 0.0) : 0.0;
      out.s_c = (double(k) + s) * h + x_end / out.e;
      return out;
    }
    x = x1;
    v = v1;
  }
  return out;  // not ended within the window: alpha is too large for a rebound (NaNs)
}

double tsuji_restitution(double alpha, bool clamp) { return tsuji_collision(alpha, clamp).e; }

}  // namespace granref::contact
