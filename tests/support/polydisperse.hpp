#pragma once
// Grains of many sizes for the tests: a gas periodic in x, y and z whose
// radii are uniform in [R0 / sqrt(ratio), R0 sqrt(ratio)] (so R_max / R_min =
// ratio, R0 = d/2 their geometric mean), masses as R^3 (the unit sphere's
// density), placed by random sequential addition with centres at least
// (1 - overlap) (R_i + R_j) apart (in a box of side at least 5 R_max, so a
// small N is sparser), Gaussian velocities of rms v_rms and spins
// of rms w_rms, and the contact model asked for.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "granref/contact/dispatch.hpp"
#include "granref/core/random.hpp"
#include "granref/core/system.hpp"
#include "granref/scene/stick_slip.hpp"

namespace granref::test {

struct PolydisperseSpec {
  int N = 200;
  double ratio = 2.0;    // R_max / R_min
  double phi = 0.25;     // solid fraction
  double overlap = 0.0;  // centres at least (1 - overlap) (R_i + R_j) apart
  double v_rms = 0.3, w_rms = 0.0;
  double k_n = 1000.0, e = 0.88, mu = 0.0;
  bool hertz = false, rolling = false;
  // Hertz-Mindlin from material constants instead (two materials, grains alternating, mindlin with mu):
  // E = 1e4 and 5e3 (contact time ~20 steps of 5e-3 at these speeds), nu 0.3 and 0.25, tsuji of e
  bool material = false;
  double mu_r = 0.1;
  std::uint64_t seed = 1;
};

inline System polydisperse_gas(const PolydisperseSpec& sp) {
  Rng rng(sp.seed, 901);
  const double R0 = 0.5, lo = R0 / std::sqrt(sp.ratio), hi = R0 * std::sqrt(sp.ratio);
  std::vector<double> radius(std::size_t(sp.N)), mass(std::size_t(sp.N));
  double volume = 0.0;
  for (int i = 0; i < sp.N; ++i) {
    radius[std::size_t(i)] = rng.uniform(lo, hi);
    mass[std::size_t(i)] = std::pow(radius[std::size_t(i)] / R0, 3);
    volume += 4.0 / 3.0 * M_PI * std::pow(radius[std::size_t(i)], 3);
  }
  // (at least 5 R_max: a cell list's box must exceed twice its list radius, 2 R_max + skin)
  const double L = std::max(std::cbrt(volume / sp.phi), 5.0 * hi);
  System s;
  s.box = Box{L, L, L};
  s.scene = SceneKind::cooling;
  s.m = 1.0;
  s.contact = contact::make_model(1.0, sp.k_n, sp.e, false, {1.0, 0.0, 0.0});
  if (sp.hertz) s.contact.normal = contact::Normal::hertz;
  if (sp.mu > 0) s.contact.with_friction(sp.mu, 2.0 / 7.0, 0.0);
  if (sp.rolling) s.contact.with_rolling(sp.mu_r, 0.0, 0.5);
  for (int i = 0; i < sp.N; ++i) {
    for (int tries = 0;; ++tries) {
      if (tries > 100000) throw std::runtime_error("polydisperse_gas: could not place every grain");
      const double x = rng.uniform(0.0, L), y = rng.uniform(0.0, L), z = rng.uniform(0.0, L);
      bool free = true;
      for (std::size_t k = 0; k < s.p.size() && free; ++k) {
        double dx = s.p.x[k] - x, dy = s.p.y[k] - y, dz = s.p.z[k] - z;
        s.box.minimum_image(dx, dy, dz);
        const double dmin = (1.0 - sp.overlap) * (radius[k] + radius[std::size_t(i)]);
        free = dx * dx + dy * dy + dz * dz >= dmin * dmin;
      }
      if (!free) continue;
      s.p.add(x, y, z, Body::grain);
      break;
    }
    s.p.vx.back() = sp.v_rms * rng.normal(); s.p.vy.back() = sp.v_rms * rng.normal(); s.p.vz.back() = sp.v_rms * rng.normal();
    if (sp.mu > 0) {
      s.p.wx.back() = sp.w_rms * rng.normal(); s.p.wy.back() = sp.w_rms * rng.normal(); s.p.wz.back() = sp.w_rms * rng.normal();
    }
  }
  s.n_grains = s.bottom_begin = s.bottom_end = s.p.size();
  give_own_sizes(s, radius, mass);
  if (sp.material) {
    Params P;
    P.scene.d = 1.0;
    P.contact.normal = "hertz_material";
    P.contact.damping = "tsuji";
    P.contact.e = sp.e;
    P.contact.mu = sp.mu;
    P.contact.tangential = "mindlin";
    P.contact.gamma_t_ratio = 0.5;
    if (sp.rolling) { P.contact.rolling = "sds"; P.contact.mu_r = sp.mu_r; P.contact.k_r = 100.0; }
    P.materials = {MaterialParams{1e4, 0.3}, MaterialParams{5e3, 0.25}};
    s.contact = contact_model_for(P);
    give_own_sizes(s, s.p.radius, s.p.mass);
    for (std::size_t i = 0; i < s.p.size(); ++i) s.p.material.push_back(std::uint8_t(i % 2));
  }
  return s;
}

}  // namespace granref::test
