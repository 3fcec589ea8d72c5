// A short driven stick-slip run: its macroscopic friction and slip rate
// against granref's reference engine, with error bars (stick_slip_case.hpp).
#include "granref/validate/stick_slip_case.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/observe/slip_detector.hpp"
#include "granref/protocol/cadence.hpp"
#include "granref/protocol/prepare.hpp"
#include "stick_slip_reference.hpp"

namespace granref::validation {

Params stick_slip_case_params() {
  Params P;
  P.scene.N = 60;
  P.scene.Lx = 8.0;
  P.scene.Ly = 4.0;
  P.scene.top_plate_mass = 32.0;  // one m per plate grain, as the default scene
  P.contact.mu = 0.5;
  P.contact.gamma_t = 0.0;
  P.contact.damping = "mass_velocity";  // one gamma_n: LAMMPS gran/hooke's law for every pair
  return P;
}

System stick_slip_case_start(const Params& P) {
  System s = prepared_stick_slip(P, "reference");
  auto engine = make_engine("cell_list", engine_config_for(s, P.integrate));
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  SlipDetector detector(P.run.slip_threshold, P.run.slip_min_duration, P.scene.Lx * P.scene.Ly);
  bool found = false;
  Cadence cadence(cfg.dt);
  cadence.each_step([&](long long) {
    const auto slip = detector.update(s.t, s.top.X, s.top.VX, s.k_m * (s.X_end - s.top.X));
    found = slip && slip->S >= kStickSlipMinSize;
  });
  long long k = 0;
  cadence.run(k, std::llround(10.0 * kStickSlipDuration / cfg.dt), [&] { velocity_verlet_step(s, *engine, cfg); },
              [&] { return found; });
  if (!found) throw std::runtime_error("stick_slip_short: the cell did not slip by 1 d (the scene changed?)");
  s.history.clear();  // every contact new, as in any other code's input
  return s;
}

StickSlipStatistics stick_slip_statistics(const std::vector<PlateSample>& path, const System& start, const Params& P) {
  if (path.size() < 2) throw std::runtime_error("stick_slip_short: no plate path");
  SlipDetector detector(P.run.slip_threshold, P.run.slip_min_duration, P.scene.Lx * P.scene.Ly);
  for (const auto& x : path) detector.update(x.t, x.X, x.VX, x.F);
  StickSlipStatistics st;
  st.duration = path.back().t - start.t;
  const double pA = start.pressure_force;
  double sum = 0.0, sum2 = 0.0;
  for (const Slip& slip : detector.slips()) {
    if (slip.S < kStickSlipMinSize) continue;
    const double mu = slip.F_before / pA;
    ++st.n_slips;
    sum += mu;
    sum2 += mu * mu;
  }
  if (st.n_slips > 0) st.mu_mean = sum / st.n_slips;
  if (st.n_slips > 1)
    st.mu_spread = std::sqrt(std::max(0.0, (sum2 - st.n_slips * st.mu_mean * st.mu_mean) / (st.n_slips - 1)));
  st.rate = st.n_slips / st.duration;
  return st;
}

CaseResult stick_slip_short(Code& code, const std::string& dir) {
  CaseResult r{"stick_slip_short", {}, {}, {}};
  const Params P = stick_slip_case_params();
  const System s0 = stick_slip_case_start(P);
  const long long steps = std::llround(kStickSlipDuration / P.integrate.dt);
  const auto path = code.drive(s0, P, steps, kStickSlipEvery, (std::filesystem::path(dir) / "drive").string());
  const StickSlipStatistics got = stick_slip_statistics(path, s0, P);
  const auto& ref = kStickSlipReference;
  if (got.n_slips == 0) throw std::runtime_error("no slip of S >= 1 d in the run (expected about " +
                                                 fmt::format("{:.1f}", ref.rate * got.duration) + ")");
  // The code's mean over its n slips scatters by the reference's slip-to-slip
  // spread over sqrt(n) (slips taken as independent), the reference's own
  // mean by its standard error; 3 standard errors of the difference.
  const double se_ref_mu = ref.mu_spread / std::sqrt(double(ref.n_slips));
  const double tol_mu = 3.0 * std::sqrt(ref.mu_spread * ref.mu_spread / got.n_slips + se_ref_mu * se_ref_mu);
  r.checks.push_back({fmt::format("F_before / (p Lx Ly), mean of {} slips", got.n_slips), ref.mu_mean, got.mu_mean,
                      tol_mu,
                      fmt::format("granref's reference engine over t = {:.0f} from the same state ({} slips, spread "
                                  "{:.3f}); tolerance 3 standard errors of the difference (slips independent)",
                                  ref.duration, ref.n_slips, ref.mu_spread)});
  // Slip counts as Poisson: the code's count over T scatters by sqrt(rate T) / T.
  const double tol_rate = 3.0 * std::sqrt(ref.rate / got.duration + ref.rate / ref.duration);
  r.checks.push_back({"slips of S >= 1 d per unit time", ref.rate, got.rate, tol_rate,
                      fmt::format("the reference engine's count over t = {:.0f} ({}); tolerance 3 standard errors of "
                                  "the difference of two Poisson rates",
                                  ref.duration, ref.n_slips)});
  return r;
}

}  // namespace granref::validation
