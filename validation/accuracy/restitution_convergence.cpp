// Restitution of a binary collision against dt, averaged over the phase of the
// step grid (4096 phases), for grain-grain and grain-plate, clamped or not,
// beside the first-order prediction of the modified equation (see
// tests/property/test_restitution.cpp). Prints a Markdown table.
// Run: ./build/release/validation/accuracy/restitution_convergence
#include <cstdio>

#include "granref/contact/spring_dashpot.hpp"
#include "granref/scene/binary_collision.hpp"
#include "granref/protocol/collision.hpp"

using namespace granref;

int main() {
  const int n_phases = 4096;
  std::printf("| contact | clamped | dt | dt / t_c | mean e - e_target | modified-eq. c1 dt | phase jitter (max - min) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (int plate = 0; plate < 2; ++plate)
    for (int clamp = 0; clamp < 2; ++clamp)
      for (double dt : {1e-2, 5e-3, 2.5e-3, 1.25e-3, 6.25e-4, 3.125e-4}) {
        BinaryCollisionSpec sp;
        sp.against_plate = plate;
        sp.clamp = clamp;
        sp.speed = 0.1;
        const auto r = phase_averaged_restitution(sp, dt, n_phases, "reference");
        const double m_eff = plate ? 1.0 : 0.5;
        const double eta = contact::eta_for(sp.e, m_eff, sp.k_n);
        auto e_of = [&](double m) { return clamp ? contact::restitution_clamped(sp.k_n, eta, m) : contact::restitution(sp.k_n, eta, m); };
        const double target = e_of(m_eff);
        const double t_c = contact::contact_time(sp.k_n, eta, m_eff);
        std::printf("| %s | %s | %g | 1/%.0f | %.4e | %.4e | %.2e |\n", plate ? "grain-plate" : "grain-grain",
                    clamp ? "yes" : "no", dt, t_c / dt, r.mean - target, e_of(m_eff - 0.5 * eta * dt) - target, r.max - r.min);
      }
}
