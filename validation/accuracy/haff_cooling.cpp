// Homogeneous cooling against Haff's law at several densities: T / T_Haff
// at t = t0, 2 t0, 4 t0 and 8 t0 (t0 Enskog's Haff time) on granref's cell
// list, 2000 grains, e = 0.88, T0 = 0.04, for seeds 1-3, with the
// coarse-grained flow's energy share times N / 64 at the end (1 for an
// uncorrelated gas). Prints a Markdown table (docs/validation-of-other-codes.md).
// Run: ./build/release/validation/accuracy/haff_cooling
#include <cstdio>

#include "granref/analysis/kinetic_theory.hpp"
#include "granref/engine/engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/scene/cooling.hpp"

using namespace granref;

int main() {
  std::printf("| phi | seed | t0 | T/T_Haff at t0 | 2 t0 | 4 t0 | 8 t0 | flow share x N/64 at 8 t0 |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (double phi : {0.02, 0.05, 0.1})
    for (unsigned seed : {1u, 2u, 3u}) {
      CoolingSpec spec;
      spec.N = 2000;
      spec.phi = phi;
      spec.T0 = 0.04;
      spec.seed = seed;
      System s = cooling_gas(spec);
      const double t0 = kinetic::haff_t0(phi, spec.e, spec.d, spec.m, spec.T0), dt = 5e-3;
      auto engine = make_engine("cell_list", EngineConfig{s.box, s.contact});
      const StepConfig cfg{dt, 0.5};
      evaluate_forces(s, *engine);
      std::printf("| %g | %u | %.1f |", phi, seed, t0);
      for (double until : {1.0, 2.0, 4.0, 8.0}) {
        const long long n = std::llround(until * t0 / dt);
        while (s.step < n) velocity_verlet_step(s, *engine, cfg);
        std::printf(" %.4f |", granular_temperature(s) / kinetic::haff_temperature(s.t, spec.T0, t0));
      }
      std::printf(" %.2f |\n", flow_energy_fraction(s, 4) * spec.N / 64.0);
      std::fflush(stdout);
    }
}
