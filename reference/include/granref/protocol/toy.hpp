#pragma once
// The toy model's run (docs/analysis.md "The toy model"): the cage of
// scene/toy_cage.hpp (one rattler among fixed or tethered grains; in 1D
// between two walls, exact result K_n = K_0 / (1 + t_n / t_0)^2,
// t_0 = e gap / ((1 - e) v_0), t_n the flight time), run on the reference
// engine with the soft cage's tethers as external forces.
// Time is sampled into logarithmic bins of t (K, rattler collisions), and every
// collision of the rattler is recorded (onset, end, K before and after).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granref/analysis/fits.hpp"

namespace granref {

// The caged rattler's exponent for a loss per collision ~ K^(1 + eps)
// (docs/analysis.md "The toy model"): psi = 2 / (1 + 2 eps).
inline double toy_psi_prediction(double eps) { return 2.0 / (1.0 + 2.0 * eps); }

struct ToySpec {
  int dimension = 3;        // 1 or 3
  double gap = 0.05;        // free travel, in d
  double v0 = 0.1;          // initial speed of the rattler
  double e = 0.88;          // restitution (at impact speed v0 when eps > 0)
  double eps = 0.0;         // imposed epsilon: dashpot exponent 2 eps
  double k_n = 1000.0;
  double steps_per_contact = 50.0;  // dt = t_c / this
  double t_max = 1000.0;
  int bins_per_decade = 10;
  bool soft = false;        // 3D only: cage grains tethered (k_tether, eta_tether) instead of fixed
  double k_tether = 50.0;
  double eta_tether = 1.0;
  std::uint64_t seed = 1;
};

struct ToyCollision {
  double t_onset, t_end, K_before, K_after;
};

struct ToyResult {
  ToySpec spec;
  double dt = 0.0, t_c = 0.0;
  std::vector<double> t_lo, t_hi, t_mean, K, n_coll;  // log bins of t (K: the rattler's kinetic energy)
  std::vector<ToyCollision> collisions;
  double K_cage_end = 0.0;  // soft cage: the cage grains' kinetic energy at the end
};

ToyResult run_toy(const ToySpec& spec);

// Fits: psi from K = A (1 + t/t0)^-psi over the bins after t_from and after
// the first collision, the collision rate's
// exponent in K (rate ~ K^(1/2) expected) and the loss per collision's
// exponent (K^(1 + eps)).
struct ToyFit {
  analysis::DecayFit decay;      // K = A (1 + t/t0)^-psi
  double psi = 0.0, se_psi = 0.0;
  analysis::LineFit rate_vs_K;   // ln(1/flight time) on ln K during the flight
  analysis::LineFit loss_vs_K;   // ln(K_before - K_after) on ln K_before
};
ToyFit fit_toy(const ToyResult& r, double t_from = 0.0);

// Where the fit of an imposed-eps run should start. The loss per collision is
// lambda(K) = lambda_0 (K/K_0)^eps; the decay per collision is
// -ln(1 - lambda) = lambda (1 + lambda/2 + ...), whose exponent in K is
// eps (1 + lambda/2 + ...). With the collision rate ~ K^(1/2) the local decay
// exponent is 2 / (1 + 2 eps (1 + lambda/2)): relative bias
// eps lambda / (1 + 2 eps) to first order, zero at eps = 0 (self-similar, exact
// as in 1D). Returns the end of the first collision with eps lambda <= bound
// (so the bias is below `bound` psi).
double toy_fit_start(const ToyResult& r, double bound = 0.02);

nlohmann::json toy_json(const ToyResult& r, const ToyFit& f);

// The run's files in dir: toy.bins.tsv (K and collisions on log bins of t),
// toy.collisions.tsv (every collision) and toy.json (spec, fit), atomically.
void write_toy_outputs(const ToyResult& r, const ToyFit& f, const std::string& dir);

// psi over an ensemble of trajectories: the spec run with seeds seed, seed + 1,
// ..., seed + n - 1 (each fitted from toy_fit_start), their mean and the
// half-width of its 95% Student-t interval. One trajectory's fit error is far
// smaller than the spread between trajectories (the cage is chaotic), so this
// interval, not a fit's standard error, is the uncertainty of psi. n >= 2.
struct ToyEnsemble {
  std::vector<double> psi;  // one per seed
  double mean = 0.0, half_width_95 = 0.0;
};
ToyEnsemble toy_ensemble(const ToySpec& spec, int n);

}  // namespace granref
