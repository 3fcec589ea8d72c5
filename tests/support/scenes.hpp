#pragma once
// Small scenes for tests, built from the paper's parameters with fewer grains.
#include "granref/core/params.hpp"
#include "granref/scene/agitate.hpp"
#include "granref/engine/engine.hpp"
#include "granref/scene/stick_slip.hpp"
#include "granref/protocol/prepare.hpp"

namespace granref::test {

// A stick-slip cell of 8 x 4 (32 plate grains each) holding n grains, with
// frictionless grains (mu = 0) unless a test sets contact.mu: the model every
// integrator runs; tests of friction ask for it (most run both).
inline Params small_cell(int n = 160, std::uint64_t seed = 7) {
  Params P;
  P.contact.mu = 0.0;
  P.scene.N = n;
  P.scene.Lx = 8.0;
  P.scene.Ly = 4.0;
  P.scene.top_plate_mass = 32.0;  // one m per plate grain, as in the paper's scene
  P.scene.seed = seed;
  return P;
}

// Builds and prepares P's scene with engine E; returns the system ready to drive.
template <class E>
System prepared(const Params& P) {
  System s = build_stick_slip(P);
  E engine(engine_config_for(P));
  prepare_packing(s, engine, P);
  start_drive(s, engine, P);
  return s;
}

// Random grain velocities of rms v_rms and angular velocities of rms w_rms.
inline void stir(System& s, std::uint64_t seed, std::uint64_t stream, double v_rms, double w_rms = 0.0) {
  agitate_grains(s, seed, stream, v_rms, w_rms);
}

}  // namespace granref::test
