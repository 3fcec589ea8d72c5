// Homogeneous cooling against Haff's law (docs/validation-of-other-codes.md).
#include <cmath>
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "granref/analysis/kinetic_theory.hpp"
#include "granref/contact/spring_dashpot.hpp"
#include "granref/scene/cooling.hpp"
#include "case_cooling.hpp"

namespace granref::validation {


// A dilute gas (phi = 0.02, mean free path 5.7 d in a box of 29.7 d) of 1000
// grains with the paper's restitution, cooling freely for two Haff times.
CaseResult homogeneous_cooling(Code& code, const std::string& dir) {
  CaseResult r{"homogeneous_cooling", {}, {}, {}};
  CoolingSpec spec;
  spec.N = 1000;
  spec.phi = 0.02;
  spec.T0 = 0.16;
  Params P;
  P.contact.mu = 0.0;
  P.contact.k_n = spec.k_n;
  P.contact.e = spec.e;
  System s = cooling_gas(spec);
  const double dt = P.integrate.dt;
  const double t0 = kinetic::haff_t0(spec.phi, spec.e, spec.d, spec.m, spec.T0);
  const long long steps = std::llround(t0 / dt);
  // Collisions per grain up to t: the Enskog frequency integrated along
  // Haff's T(t), omega_E0 t0 ln(1 + t/t0) with omega_E0 t0 = 6 / (1 - e^2).
  const double omega_t0 = 6.0 / (1.0 - spec.e * spec.e);
  const double t_c = contact::contact_time(spec.k_n, s.contact.eta_grain_grain(), s.contact.m_eff_grain_grain());
  const double contact_fraction = kinetic::enskog_frequency(spec.phi, spec.d, spec.m, spec.T0) * t_c;
  const double sonine = std::abs(3.0 * kinetic::sonine_a2(spec.e) / 16.0);
  for (int seg = 1; seg <= 2; ++seg) {
    s = code.advance(s, P, steps, (std::filesystem::path(dir) / fmt::format("segment{}", seg)).string());
    const double t = double(seg * steps) * dt;
    const double ratio = granular_temperature(s) / kinetic::haff_temperature(t, spec.T0, t0);
    // Statistics: the energy lost by N_c = N tau / 2 collisions, each a
    // random share ((1 - e^2) m g_n^2 / 4, g_n^2 Gamma(2)-distributed over
    // collisions: relative variance 1/2) of a Poisson number (variance 1):
    // ln T is off by |ln(T/T0)| sqrt(1.5 / N_c); three of those. Theory:
    // the Sonine correction 3 |a2| / 16, the fraction of time a grain spends
    // in contact omega_E t_c (soft spheres), each taken whole.
    const double tau = omega_t0 * std::log(1.0 + t / t0);
    const double n_c = 0.5 * spec.N * tau;
    const double stat = 3.0 * 2.0 * std::log(1.0 + t / t0) * std::sqrt(1.5 / n_c);
    r.checks.push_back({fmt::format("T / T_Haff at t = {} t0", seg), 1.0, ratio, stat + sonine + contact_fraction,
                        fmt::format("Haff's law with Enskog's t0 = {:.4g} (Carnahan-Starling g(d), Maxwellian); "
                                    "tolerance 3 |ln(T/T0)| sqrt(1.5 / N_c) ({:.3g}, N_c = {:.0f} collisions), the "
                                    "Sonine correction 3 |a2| / 16 ({:.2g}), the contact time's share omega_E t_c ({:.2g})",
                                    t0, stat, n_c, sonine, contact_fraction)});
  }
  // Homogeneity: the coarse-grained flow's share of the kinetic energy and the
  // density's cell-to-cell variance, on 4^3 cells (15.6 grains each), each
  // against its value for the homogeneous gas with a bound of three standard
  // deviations of its sampling at this N (a vortex or cluster state exceeds
  // either by far):
  //  - flow * N / 64 is a sum of 64 cells' chi-square(3) terms over 192: 1,
  //    relative sd sqrt(2/192) = 0.10;
  //  - the count variance over the mean is the structure factor S(0) of hard
  //    spheres at phi (Carnahan-Starling's compressibility, (1 - phi)^4 /
  //    (1 + 4 phi + 4 phi^2 - 4 phi^3 + phi^4) = 0.853 at phi = 0.02), its
  //    sampling over 63 degrees of freedom relative sd sqrt(2/63) = 0.18.
  const double sd_flow = std::sqrt(2.0 / 192.0);
  const double flow = flow_energy_fraction(s, 4) * spec.N / 64.0;
  r.checks.push_back({"homogeneity: flow energy x N / 4^3 at t = 2 t0", 1.0, flow, 3.0 * sd_flow,
                      fmt::format("1 for independent velocities; tolerance 3 sd of its sampling, 3 sqrt(2/192) = {:.3f} "
                                  "(a sum of 64 cells' chi-square(3) terms)", 3.0 * sd_flow)});
  const double phi = spec.phi;
  const double s0 = std::pow(1.0 - phi, 4) / (1.0 + 4.0 * phi + 4.0 * phi * phi - 4.0 * phi * phi * phi + std::pow(phi, 4));
  const double sd_var = s0 * std::sqrt(2.0 / 63.0);
  const double var = count_variance_ratio(s, 4);
  r.checks.push_back({"homogeneity: cell count variance / mean at t = 2 t0", s0, var, 3.0 * sd_var,
                      fmt::format("the hard-sphere gas's S(0) = {:.4f} at phi = {} (Carnahan-Starling); tolerance 3 sd "
                                  "of a variance over 63 degrees of freedom, 3 S(0) sqrt(2/63) = {:.3f}",
                                  s0, phi, 3.0 * sd_var)});
  return r;
}

}  // namespace granref::validation
