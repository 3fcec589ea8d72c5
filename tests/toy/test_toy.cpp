// The single-rattler toy model (docs/analysis.md "The toy model"): the exact 1D
// result, psi = 2 and a collision rate ~ K^(1/2) in a rigid 3D cage, the
// imposed-epsilon law psi = 2/(1+2 eps), and the relation between the
// independently measured eps and psi in a soft cage. Each check is shown to
// reject a wrong restitution or a wrong exponent.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "granref/contact/power_dashpot.hpp"
#include "granref/protocol/toy.hpp"
#include "support/files.hpp"

using namespace granref;

namespace {
// Student-t quantiles t_{0.995, nu} for the ensemble tolerances below.
double t995(int nu) {
  static const double q[] = {0, 63.66, 9.925, 5.841, 4.604, 4.032, 3.707, 3.499, 3.355, 3.250};
  return q[std::min(nu, 9)];
}
struct Ensemble {
  double mean = 0, sd = 0;
  int n = 0;
  double tol() const { return t995(n - 1) * sd / std::sqrt(double(n)); }  // 99% two-sided on the mean
};
Ensemble ensemble(const std::vector<double>& v) {
  Ensemble e;
  e.n = int(v.size());
  for (double x : v) e.mean += x / e.n;
  for (double x : v) e.sd += (x - e.mean) * (x - e.mean) / (e.n - 1);
  e.sd = std::sqrt(e.sd);
  return e;
}
constexpr double kBias = 0.02;  // relative bias bound of toy_fit_start()
// The 1D cell of the exact result: free travel 0.2, resolved finely
// (1000 steps per contact) so that integration errors stay far below the
// effects tested.
ToySpec one_dimensional(double eps, double t_max) {
  ToySpec spec;
  spec.dimension = 1;
  spec.eps = eps;
  spec.gap = 0.2;
  spec.steps_per_contact = 1000;
  spec.t_max = t_max;
  return spec;
}
}  // namespace

TEST_CASE("1D: the stroboscopic energies follow K_n = K_0 / (1 + t_n/t_0)^2", "[toy]") {
  const ToySpec spec = one_dimensional(0.0, 400);
  const ToyResult r = run_toy(spec);
  REQUIRE(r.collisions.size() >= 20);
  // Contact time of the wall collision (m_eff = m = 1): t_n counts flight only.
  const double eta = contact::eta_for(spec.e, 1.0, spec.k_n);
  const double t_c = contact::contact_time(spec.k_n, eta, 1.0);
  // Integration error bound: the dashpot force switches on and off with a
  // jump eta v_n, so each collision's restitution is off by at most
  // J = 2 eta dt / m_eff (one step's impulse at each end); K_n = K_0 prod e_k^2
  // is then off by <= 2 n J, and the flight times by <= n J of themselves,
  // which moves the formula by <= 2 n J more; plus 2 dt / t_0 from timing.
  const double J = 2 * eta * r.dt;
  auto worst_excess = [&](double e_formula) {
    const auto& c0 = r.collisions.front();
    const double v0 = std::sqrt(2 * c0.K_after), t0 = e_formula * spec.gap / ((1 - e_formula) * v0);
    double worst = -1e300;
    for (std::size_t n = 1; n < 20; ++n) {
      const double flight = r.collisions[n].t_end - c0.t_end - double(n) * t_c;
      const double K_formula = c0.K_after / std::pow(1 + flight / t0, 2);
      const double bound = 4 * double(n) * J + 2 * r.dt / t0;
      worst = std::max(worst, std::abs(r.collisions[n].K_after / K_formula - 1) - bound);
    }
    return worst;
  };
  CHECK(worst_excess(spec.e) <= 0.0);
  // A restitution off by 0.01 in the formula breaks the bound by far.
  CHECK(worst_excess(spec.e - 0.01) > 0.1);
}

TEST_CASE("3D rigid cage: psi = 2 and a collision rate ~ K^(1/2)", "[toy]") {
  std::vector<double> psi, rate, loss;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    ToySpec spec;
    spec.steps_per_contact = 20;
    spec.t_max = 4000;  // K falls by ~(4000/4)^2: six decades
    spec.seed = seed;
    const ToyResult r = run_toy(spec);
    const ToyFit f = fit_toy(r);
    psi.push_back(f.psi);
    rate.push_back(f.rate_vs_K.c1);
    loss.push_back(f.loss_vs_K.c1);
  }
  // Tolerance: the 99% interval of the mean over 8 independent seeds (Student
  // t, from their spread: the per-run fit errors are too small because the
  // residuals of one trajectory are correlated), no bias term (eps = 0 is
  // self-similar: psi = 2 exactly, as in 1D).
  const Ensemble p = ensemble(psi), c = ensemble(rate), l = ensemble(loss);
  INFO("psi " << p.mean << " +- " << p.tol() << ", rate " << c.mean << " +- " << c.tol() << ", loss " << l.mean);
  CHECK(std::abs(p.mean - 2.0) < p.tol());
  CHECK(std::abs(c.mean - 0.5) < c.tol());
  CHECK(std::abs(l.mean - 1.0) < l.tol());
  CHECK(p.tol() < 0.1);  // the check is sharp enough to mean something
  CHECK(std::abs(p.mean - 2.0 / 1.5) > p.tol());  // a wrong law (psi = 2/(1+2*0.25)) is rejected
}

namespace {
// psi over n_seeds runs at eps, with the bias allowance kBias psi (see toy_fit_start).
void check_imposed_eps(double eps, double gap, double v0, std::uint64_t seed0, int n_seeds, double t_max) {
  std::vector<double> psi, loss;
  for (int k = 0; k < n_seeds; ++k) {
    ToySpec spec;
    spec.eps = eps;
    spec.gap = gap;
    spec.v0 = v0;
    spec.steps_per_contact = 20;
    spec.t_max = t_max;
    spec.seed = seed0 + std::uint64_t(k);
    const ToyResult r = run_toy(spec);
    const ToyFit f = fit_toy(r, toy_fit_start(r, kBias));
    psi.push_back(f.psi);
    loss.push_back(f.loss_vs_K.c1);
  }
  const double expected = 2.0 / (1.0 + 2.0 * eps);
  const Ensemble p = ensemble(psi);
  const double tol = p.tol() + kBias * expected;
  INFO("eps " << eps << ": psi " << p.mean << " +- " << tol << " (expected " << expected << ")");
  CHECK(std::abs(p.mean - expected) < tol);
  // Per collision, the loss scales as K^(1+eps) (the law's design).
  const Ensemble l = ensemble(loss);
  CHECK(std::abs(l.mean - (1 + eps)) < l.tol() + 0.05);
  // The per-interval confusion (psi = 2/(1+eps)) is rejected when eps is large enough to tell.
  if (eps >= 0.25) CHECK(std::abs(p.mean - 2.0 / (1.0 + eps)) > tol);
}
}  // namespace

TEST_CASE("imposed eps: psi = 2/(1+2 eps) at eps = 0.5", "[toy]") {
  check_imposed_eps(0.5, 0.05, 0.1, 1, 6, 6000);  // K falls by ~1e3 at psi = 1
}

TEST_CASE("imposed eps: psi = 2/(1+2 eps) at eps = 0.25", "[toy][slow]") { check_imposed_eps(0.25, 0.05, 0.1, 1, 6, 10000); }

TEST_CASE("imposed eps: psi = 2/(1+2 eps) for any eps, cage, energy and seed", "[toy][slow]") {
  rc::prop("eps in [0, 0.5], gap in [0.02, 0.1], v0 in [0.05, 0.2]", [] {
    const double eps = *rc::gen::inRange(0, 51) / 100.0;
    const double gap = *rc::gen::inRange(2, 11) / 100.0;
    const double v0 = *rc::gen::inRange(5, 21) / 100.0;
    const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1u << 20);
    // Enough time for ~3 decades of K at the slowest decay (psi = 1).
    check_imposed_eps(eps, gap, v0, seed, 6, 10000 * (gap / 0.05) * (0.1 / v0));
  });
}

TEST_CASE("soft cage: the measured eps and psi obey psi = 2/(1+2 eps)", "[toy]") {
  // Tethered cage grains take energy from the rattler (and give it back);
  // eps is measured from the rattler's loss per collision, psi from its K(t),
  // independently. With linear tethers the system is scale-free, so eps ~ 0
  // is expected too; the test is the relation, with the tolerance of the two
  // ensemble errors propagated (d psi / d eps = -4/(1+2 eps)^2).
  std::vector<double> psi, eps;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    ToySpec spec;
    spec.soft = true;
    spec.k_tether = 50;
    spec.eta_tether = 1;
    spec.steps_per_contact = 20;
    spec.t_max = 4000;
    spec.seed = seed;
    const ToyResult r = run_toy(spec);
    const ToyFit f = fit_toy(r);
    psi.push_back(f.psi);
    eps.push_back(f.loss_vs_K.c1 - 1.0);
    CHECK(r.K_cage_end > 0.0);  // the cage did take energy
  }
  const Ensemble p = ensemble(psi), e = ensemble(eps);
  const double slope = 4.0 / std::pow(1 + 2 * e.mean, 2);
  const double tol = std::hypot(p.tol(), slope * e.tol());
  INFO("psi " << p.mean << ", eps " << e.mean << ", tol " << tol);
  CHECK(std::abs(p.mean - 2.0 / (1.0 + 2.0 * e.mean)) < tol);
}

TEST_CASE("the power dashpot's loss per collision follows its weak-damping formula", "[toy][contact]") {
  // 1D, eps = 0.3: every collision is head-on, so lambda = 1 - K_after/K_before
  // is the law's own loss at impact speed v = sqrt(2 K_before). Against
  // power_dashpot_loss() (first order in eta): agreement to O(lambda) (the
  // second-order term of the weak-damping expansion) plus the integrator's
  // 2 eta dt / m per end of the contact (see the 1D test), at 1000 steps per contact.
  const ToySpec spec = one_dimensional(0.3, 2000);
  const ToyResult r = run_toy(spec);
  REQUIRE(r.collisions.size() > 30);
  const double eta = contact::eta_for(spec.e, 1.0, spec.k_n);
  for (const auto& c : r.collisions) {
    const double lambda = 1 - c.K_after / c.K_before, v = std::sqrt(2 * c.K_before);
    const double predicted = contact::power_dashpot_loss(eta, spec.eps, v, spec.v0, 1.0, spec.k_n);
    CHECK(std::abs(lambda - predicted) <= predicted * predicted + 4 * eta * r.dt);
  }
  // A different exponent in the formula is rejected over the same collisions.
  const auto& first = r.collisions.front();
  const auto& last = r.collisions.back();
  const double ratio = (1 - last.K_after / last.K_before) / (1 - first.K_after / first.K_before);
  const double k_ratio = last.K_before / first.K_before;
  CHECK(std::abs(std::log(ratio) / std::log(k_ratio) - spec.eps) < 0.02);
}

TEST_CASE("the toy's ensemble is its seeds' runs, and the outputs are written", "[toy]") {
  ToySpec spec;
  spec.t_max = 1500.0;
  spec.seed = 5;
  const ToyEnsemble e = toy_ensemble(spec, 3);
  REQUIRE(e.psi.size() == 3);
  for (int k = 0; k < 3; ++k) {  // member k is the plain run with seed 5 + k
    ToySpec s = spec;
    s.seed = 5 + std::uint64_t(k);
    const ToyResult r = run_toy(s);
    CHECK(e.psi[std::size_t(k)] == fit_toy(r, toy_fit_start(r)).psi);
  }
  CHECK(e.psi[0] != e.psi[1]);  // different trajectories
  // The 95% half-width is t_{0.975, n-1} sem of the three psi. For two degrees
  // of freedom Student's quantile has the closed form t_p = (2p - 1) / sqrt(2 p (1 - p))
  // (4.3026527...), so the check does not lean on the GSL call it checks; the
  // few roundings on either side bound the difference by ~1e-15 relative.
  const double mean = (e.psi[0] + e.psi[1] + e.psi[2]) / 3;
  double ss = 0.0;
  for (double p : e.psi) ss += (p - mean) * (p - mean);
  const double sem = std::sqrt(ss / 2 / 3);
  const double t_975 = 0.95 / std::sqrt(2 * 0.975 * 0.025);
  CHECK(e.mean == Approx(mean).epsilon(1e-14));
  CHECK(e.half_width_95 == Approx(t_975 * sem).epsilon(1e-12));
  CHECK_THROWS_AS(toy_ensemble(spec, 1), std::invalid_argument);
  const auto dir = granref::test::scratch_dir("toy-outputs");
  std::filesystem::remove_all(dir);
  const ToyResult r = run_toy(spec);
  write_toy_outputs(r, fit_toy(r), dir.string());
  for (const char* f : {"toy.bins.tsv", "toy.collisions.tsv", "toy.json"}) CHECK(std::filesystem::exists(dir / f));
  std::filesystem::remove_all(dir);
}
