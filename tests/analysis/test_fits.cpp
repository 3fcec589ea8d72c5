// Fits of Eq. 1 and the collapse of Eq. 2 on synthetic data with known
// parameters: recovered within their error bars, error bars honest (they
// cover the truth at the nominal rate over many seeds), and a collapse
// measure that is small only for the right alpha and tau_c.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <array>
#include <cmath>

#include "granref/analysis/collapse.hpp"
#include "granref/analysis/fits.hpp"
#include "granref/core/random.hpp"

using namespace granref;
using namespace granref::analysis;

namespace {
// Eq. 1 sampled at n points log-spaced over [10, 1e5], with Gaussian noise
// of standard deviation sigma in ln K (log-binned replica data look so).
Curve synthetic(const Eq1Params& p, double sigma, std::uint64_t seed, int n = 50, double lo = 10, double hi = 1e5) {
  Curve c;
  Rng rng(seed, 3);
  for (int i = 0; i < n; ++i) {
    const double tau = lo * std::pow(hi / lo, (i + 0.5) / n);
    c.tau.push_back(tau);
    c.K.push_back(eq1(p, tau) * std::exp(sigma * rng.normal()));
    c.s_log.push_back(sigma);
  }
  return c;
}
}  // namespace

TEST_CASE("the Eq. 1 fit recovers known parameters from noisy data", "[analysis][property]") {
  rc::prop("psi1, psi2, tau_c, noise", [] {
    Eq1Params p;
    p.psi1 = *rc::gen::inRange(100, 160) / 100.0;
    p.psi2 = p.psi1 + *rc::gen::inRange(30, 80) / 100.0;  // a visible crossover
    p.tau_c = std::pow(10.0, *rc::gen::inRange(250, 410) / 100.0);  // inside the data's range, >= 1.5 decades from its ends
    p.A = std::pow(10.0, *rc::gen::inRange(-20, 20) / 10.0);
    const double sigma = *rc::gen::inRange(1, 6) / 100.0;
    const Curve c = synthetic(p, sigma, *rc::gen::inRange<std::uint64_t>(1, 1u << 30));
    const Eq1Fit f = fit_eq1(c.tau, c.K, c.s_log);
    RC_ASSERT(f.converged);
    // 5 standard errors: a failure here is a 1-in-10^6 event, not noise.
    RC_ASSERT(std::abs(f.value.psi1 - p.psi1) < 5 * f.se.psi1);
    RC_ASSERT(std::abs(f.value.psi2 - p.psi2) < 5 * f.se.psi2);
    RC_ASSERT(std::abs(std::log(f.value.tau_c / p.tau_c)) < 5 * f.se.tau_c / f.value.tau_c);
    RC_ASSERT(f.rms_log < 2 * sigma);
  });
}

TEST_CASE("Eq. 1 error bars cover the truth at the nominal rate", "[analysis]") {
  const Eq1Params p{2.0, 1.3, 1.8, 7000.0};
  const int n_seeds = 400;
  // 1.96 se is a 95% interval. Over 400 independent seeds the number of hits
  // is binomial: mean 380, sd 4.4; accept mean +- 3 sd. Too small error bars
  // (overconfident) or too large (useless) both fail.
  auto covered = [&](bool weighted) {
    int psi1 = 0, psi2 = 0, tau_c = 0;
    for (int seed = 1; seed <= n_seeds; ++seed) {
      Curve c = synthetic(p, 0.03, std::uint64_t(seed));
      if (!weighted) c.s_log.clear();
      const Eq1Fit f = fit_eq1(c.tau, c.K, c.s_log);
      psi1 += std::abs(f.value.psi1 - p.psi1) <= 1.96 * f.se.psi1;
      psi2 += std::abs(f.value.psi2 - p.psi2) <= 1.96 * f.se.psi2;
      tau_c += std::abs(std::log(f.value.tau_c / p.tau_c)) <= 1.96 * f.se.tau_c / f.value.tau_c;
    }
    return std::array<int, 3>{psi1, psi2, tau_c};
  };
  for (bool weighted : {true, false}) {
    INFO("weighted = " << weighted);
    for (int hits : covered(weighted)) {
      CHECK(hits >= 367);
      CHECK(hits <= 393);
    }
  }
}

TEST_CASE("the joint fit shares psi1 and psi2 and keeps tau_c per curve", "[analysis]") {
  std::vector<Curve> curves;
  const std::vector<double> tau_c = {2000.0, 5000.0, 12000.0};
  for (std::size_t k = 0; k < tau_c.size(); ++k)
    curves.push_back(synthetic({1.0 + k, 1.3, 1.8, tau_c[k]}, 0.03, 100 + k));
  const JointFit j = fit_eq1_joint(curves);
  REQUIRE(j.converged);
  CHECK(std::abs(j.psi1 - 1.3) < 5 * j.se_psi1);
  CHECK(std::abs(j.psi2 - 1.8) < 5 * j.se_psi2);
  for (std::size_t k = 0; k < tau_c.size(); ++k) CHECK(std::abs(std::log(j.tau_c[k] / tau_c[k])) < 5 * j.se_tau_c[k] / j.tau_c[k]);
  // Sharing the exponents makes them better determined than any single fit.
  const Eq1Fit single = fit_eq1(curves[1].tau, curves[1].K, curves[1].s_log);
  CHECK(j.se_psi1 < single.se.psi1);
}

TEST_CASE("power-law and line fits are exact on exact data", "[analysis]") {
  std::vector<double> tau, K;
  for (int i = 0; i < 20; ++i) { tau.push_back(std::pow(10.0, 1 + 0.2 * i)); K.push_back(3.0 * std::pow(tau.back(), -2.0)); }
  const PowerLawFit f = fit_power_law(tau, K, 100, 1e4);
  CHECK(f.n == 11);
  CHECK(f.psi == Approx(2.0).epsilon(1e-12));
  CHECK(f.B == Approx(3.0).epsilon(1e-10));
  CHECK_THROWS(fit_power_law(tau, K, 1e6, 1e7));
}

TEST_CASE("the collapse measure is small for Eq. 2 curves and large for a wrong alpha or tau_c", "[analysis]") {
  const double psi1 = 1.3, psi2 = 1.8, alpha = alpha_of_psi1(psi1);
  CHECK(alpha == Approx(1.3 + 1.3 / 2.3));
  std::vector<Curve> curves;
  const std::vector<double> tau_c = {1500.0, 4000.0, 9000.0, 20000.0};
  for (double tc : tau_c) {
    Curve c;
    for (int i = 0; i < 60; ++i) {
      const double tau = 10 * std::pow(1e4, (i + 0.5) / 60);  // [10, 1e5]
      const double x = tau / tc;
      c.tau.push_back(tau);
      c.K.push_back(std::pow(tc, -alpha) * std::pow(x, -psi1) * std::pow(x + 1, psi1 - psi2));  // Eq. 2
    }
    curves.push_back(c);
  }
  const Collapse right = collapse_quality(curves, tau_c, alpha);
  // Exact data: only the linear interpolation between samples 0.067 apart in
  // ln tau leaves a residue, of order (curvature * h^2 / 8)^2: ~1e-8.
  CHECK(right.quality < 1e-6);
  CHECK(right.raw_spread > 0.1);
  CHECK(collapse_quality(curves, tau_c, alpha + 0.3).quality > 0.1);
  std::vector<double> wrong = tau_c;
  wrong[0] *= 3;
  CHECK(collapse_quality(curves, wrong, alpha).quality > 0.01);
  CHECK(fit_alpha(curves, tau_c) == Approx(alpha).margin(1e-3));
}

TEST_CASE("the noise floor of a collapse is the curves' noise and the verdict follows it", "[analysis]") {
  const double psi1 = 1.3, psi2 = 1.8, alpha = alpha_of_psi1(psi1), sigma = 0.1;
  const std::vector<double> tau_c = {1500.0, 2500.0, 4000.0, 6000.0, 9000.0, 13000.0, 20000.0, 30000.0};
  // Eq. 2 curves, A = tau_c^(psi1 - alpha), with noise sigma in ln K; the
  // models are the true curves, so no parameter is fitted (p = 0).
  auto make = [&](std::uint64_t seed, const std::vector<double>& tcs) {
    std::vector<Curve> curves;
    std::vector<Eq1Params> models;
    for (std::size_t k = 0; k < tcs.size(); ++k) {
      const Eq1Params p{std::pow(tcs[k], psi1 - alpha), psi1, psi2, tcs[k]};
      curves.push_back(synthetic(p, sigma, seed * 100 + k, 40));
      models.push_back(p);
    }
    return std::make_pair(curves, models);
  };
  const auto [curves, models] = make(1, tau_c);
  const NoiseFloor n = noise_floor(curves, models, 0.0, tau_c, alpha);
  // 8 x 40 squared residuals of variance sigma^2: relative sd sqrt(2/320) =
  // 0.079; 4 sd allowed.
  CHECK(n.floor == Approx(sigma * sigma).epsilon(4 * 0.079));
  CHECK(n.bound > n.floor);
  CHECK(collapse_verdict(collapse_quality(curves, tau_c, alpha), n) == "collapse");
  CHECK(collapse_verdict(collapse_quality(curves, tau_c, alpha + 0.3), n) == "no collapse");
  // Curves that differ by noise alone: nothing to collapse.
  const std::vector<double> same(tau_c.size(), 4000.0);
  const auto [alike, alike_models] = make(2, same);
  const NoiseFloor na = noise_floor(alike, alike_models, 0.0, same, alpha);
  CHECK(collapse_verdict(collapse_quality(alike, same, alpha), na) == "raw curves agree within noise");
  // The bound is a one-sided 3-sigma limit (and interpolation lowers the
  // noise): true Eq. 2 data must pass in >= 99 of 100 seeds.
  int passed = 0;
  for (std::uint64_t seed = 10; seed < 110; ++seed) {
    const auto [c, m] = make(seed, tau_c);
    passed += collapse_verdict(collapse_quality(c, tau_c, alpha), noise_floor(c, m, 0.0, tau_c, alpha)) == "collapse";
  }
  CHECK(passed >= 99);
  CHECK_THROWS(noise_floor(curves, models, 40.0, tau_c, alpha));  // no more points than parameters
}

TEST_CASE("the fit-free collapse passes Eq. 2 curves at their own times and its control fails shuffled ones",
          "[analysis]") {
  // Eq. 2 curves (A = tau_c^(psi1 - alpha)) with noise 0.1 in ln K, the true
  // curves as the noise models (p = 0), as in the test above. Rescaled by the
  // true tau_c they collapse; the control finds no shuffled assignment as good
  // (tau_c spread over a factor 20, so a wrong one is far off).
  const double psi1 = 1.3, psi2 = 1.8, alpha = alpha_of_psi1(psi1), sigma = 0.1;
  const std::vector<double> tau_c = {1500.0, 3000.0, 6000.0, 12000.0, 30000.0};
  std::vector<Curve> curves;
  std::vector<Eq1Params> models;
  for (std::size_t k = 0; k < tau_c.size(); ++k) {
    const Eq1Params p{std::pow(tau_c[k], psi1 - alpha), psi1, psi2, tau_c[k]};
    curves.push_back(synthetic(p, sigma, 500 + k, 40));
    models.push_back(p);
  }
  const FitFreeCollapse f = fit_free_collapse(curves, tau_c, alpha, models, 0.0);
  CHECK(f.verdict == "collapse");
  CHECK(f.n_shuffled == 119);  // 5! - 1: every permutation but the identity
  CHECK(f.p_shuffled < 0.05);
  CHECK(f.verdict_with_control == "collapse");
  // The power of the control: curves that differ by noise alone, given times
  // unrelated to them (the same factor 20), are rescaled no better by the true
  // assignment than by the shuffled ones: never "collapse" with the control.
  std::vector<Curve> alike;
  std::vector<Eq1Params> alike_models;
  for (std::size_t k = 0; k < tau_c.size(); ++k) {
    const Eq1Params p{std::pow(4000.0, psi1 - alpha), psi1, psi2, 4000.0};
    alike.push_back(synthetic(p, sigma, 600 + k, 40));
    alike_models.push_back(p);
  }
  const FitFreeCollapse g = fit_free_collapse(alike, tau_c, alpha, alike_models, 0.0);
  CHECK(g.verdict_with_control != "collapse");
  CHECK_THROWS(fit_free_collapse(curves, {1.0, NAN, 1.0, 1.0, 1.0}, alpha, models, 0.0));  // a time missing
}

TEST_CASE("the shared power law is exact on exact curves and its error bar covers the truth", "[analysis]") {
  // Exact curves B_k tau^-1.8 with B_k over two decades: psi and every B_k to round-off.
  std::vector<Curve> exact;
  const std::vector<double> B = {0.02, 0.3, 2.0};
  for (std::size_t k = 0; k < B.size(); ++k) {
    Curve c;
    for (int i = 0; i < 15 + int(k); ++i) {
      c.tau.push_back(std::pow(10.0, 1 + 0.25 * i + 0.1 * double(k)));
      c.K.push_back(B[k] * std::pow(c.tau.back(), -1.8));
    }
    exact.push_back(c);
  }
  const JointPowerLaw f = fit_power_law_joint(exact);
  CHECK(f.n == 15 + 16 + 17);
  CHECK(f.psi == Approx(1.8).epsilon(1e-12));
  for (std::size_t k = 0; k < B.size(); ++k) CHECK(f.B[k] == Approx(B[k]).epsilon(1e-10));
  CHECK(f.rms_log < 1e-10);
  for (std::size_t k = 0; k < B.size(); ++k) CHECK(f.se_ln_B[k] < 1e-10);
  // With noise sigma = 0.1 in ln K, the 1.96-se interval covers psi, and
  // each curve's ln B_k, in 95% of 400 seeds: binomial mean 380, sd 4.4;
  // accept +- 3 sd (each curve's count on its own: the four share the slope).
  int hits = 0;
  std::array<int, 4> hits_B{};
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    std::vector<Curve> noisy;
    for (std::size_t k = 0; k < 4; ++k) noisy.push_back(synthetic({0.1 * double(k + 1), 1.8, 1.8, 1e3}, 0.1, seed * 10 + k, 30));
    const JointPowerLaw g = fit_power_law_joint(noisy);
    hits += std::abs(g.psi - 1.8) <= 1.96 * g.se_psi;
    for (std::size_t k = 0; k < 4; ++k)
      hits_B[k] += std::abs(std::log(g.B[k]) - std::log(0.1 * double(k + 1))) <= 1.96 * g.se_ln_B[k];
  }
  CHECK(hits >= 367);
  CHECK(hits <= 393);
  for (int h : hits_B) {
    CHECK(h >= 367);
    CHECK(h <= 393);
  }
  CHECK_THROWS(fit_power_law_joint({}));
  Curve one_point;
  one_point.tau = {10.0};
  one_point.K = {1.0};
  CHECK_THROWS(fit_power_law_joint({one_point, one_point}));
  Curve negative = exact[0];
  negative.K[3] = -1.0;
  CHECK_THROWS(fit_power_law_joint({negative, exact[1]}));
}

TEST_CASE("Eq. 2 is judged only where every tau_c is determined", "[analysis]") {
  CHECK(why_tau_c_undetermined(true, {700.0, 7000.0}, {300.0, 6999.0}).empty());
  CHECK(why_tau_c_undetermined(false, {700.0, 7000.0}, {300.0, 600.0}) == "the fit giving tau_c did not converge");
  CHECK(why_tau_c_undetermined(true, {700.0, 1e11}, {300.0, 3e16}) == "1 of 2 tau_c have a standard error beyond their value");
  CHECK(!why_tau_c_undetermined(true, {NAN, 7000.0}, {1.0, 1.0}).empty());
  CHECK_THROWS(why_tau_c_undetermined(true, {700.0}, {}));
  NoiseFloor n;
  n.bound = 0.5;
  CHECK(raw_verdict(0.4, n) == "tau_c not determined: raw curves agree within noise");
  CHECK(raw_verdict(0.6, n) == "tau_c not determined: raw curves differ beyond noise");
}
