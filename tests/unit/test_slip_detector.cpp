// Slip detection on synthetic plate-velocity traces with known slips.
#include <catch2/catch.hpp>

#include <cmath>

#include "granref/core/random.hpp"
#include "granref/observe/slip_detector.hpp"

using namespace granref;

namespace {
// A trace sampled at dt: v(t) = V_creep + sum of half-sine pulses of height
// peak over [start, start + width]; X integrates v exactly enough (dt small).
struct Pulse { double start, width, peak; };
double v_of(double t, const std::vector<Pulse>& pulses, double creep) {
  double v = creep;
  for (const auto& p : pulses)
    if (t >= p.start && t <= p.start + p.width) v += p.peak * std::sin(M_PI * (t - p.start) / p.width);
  return v;
}
}  // namespace

TEST_CASE("slips found at the threshold crossings, sizes from the displacement", "[slips]") {
  const double th = 1e-2, dt = 1e-3;
  const std::vector<Pulse> pulses = {{10.0, 5.0, 0.5}, {30.0, 2.0, 1.0}, {50.0, 20.0, 0.05}};
  SlipDetector det(th, 0.5, 100.0);
  double X = 0.0, F = 10.0;
  for (long long k = 0; k <= 80000; ++k) {
    const double t = k * dt, v = v_of(t, pulses, 0.001);
    X += v * dt;
    F -= v * dt;  // spring unloads as the plate advances
    det.update(t, X, v, F);
  }
  REQUIRE(det.slips().size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    const Pulse& p = pulses[i];
    // crossings of the half sine: peak sin(pi u) = th - creep
    const double u = std::asin((th - 0.001) / p.peak) / M_PI;
    const auto& s = det.slips()[i];
    CHECK(s.t_start == Approx(p.start + u * p.width).margin(2 * dt));
    CHECK(s.t_s == Approx(p.start + (1 - u) * p.width).margin(2 * dt));
    CHECK(s.duration == Approx(s.t_s - s.t_start));
    // size: nearly the whole pulse integral 2 peak width / pi (minus the tails below threshold)
    CHECK(s.S == Approx(2 * p.peak * p.width / M_PI).epsilon(0.05));
    CHECK(s.F_before - s.F_after == Approx(s.S));
    CHECK(s.stress_drop == Approx(s.S / 100.0));
  }
}

TEST_CASE("noise around the threshold is not a slip and a slip under way at the end is reported as ongoing", "[slips]") {
  const double th = 1e-2, dt = 1e-3;
  SlipDetector det(th, 0.5, 100.0);
  Rng rng(3, 0);
  double X = 0;
  // creep at the threshold with noise: many short crossings, none lasting 0.5
  for (long long k = 0; k < 20000; ++k) {
    const double t = k * dt, v = th + 2e-3 * rng.normal();
    X += v * dt;
    det.update(t, X, v, 0.0);
  }
  CHECK(det.slips().empty());
  // a slip that starts and never ends
  for (long long k = 20000; k < 30000; ++k) {
    const double t = k * dt;
    X += 0.3 * dt;
    det.update(t, X, 0.3, 0.0);
  }
  CHECK(det.slips().empty());
  REQUIRE(det.in_slip());
  const auto on = det.ongoing(30.0, X, 0.0);
  REQUIRE(on);
  CHECK(on->t_start == Approx(20.0).margin(0.05));  // may begin at a noise crossing just before
  CHECK(on->S == Approx(3.0).margin(0.01));
}
