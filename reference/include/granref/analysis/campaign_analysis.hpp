#pragma once
// `granref analyze`: a campaign's replicas (their <id>.bins.tsv) turned into
// the paper's numbers.
//  - per replica: the Eq. 1 fit (A, psi1, psi2, tau_c with standard errors);
//  - jointly over the Q = 1 replicas: psi1, psi2 shared (the paper averages
//    over 10 slips);
//  - dissipation (Fig. 4): ln(-Delta K) against ln K in the windows before
//    and after tau_c, per fixed interval dtau and per rattler collision.
//    Over a fixed interval the loss scales as K^(3/2 + eps) (collision rate
//    ~ K^(1/2)); per collision as K^(1 + eps) (docs/model.md). Each slope is
//    reported with both readings and the psi = 2/(1+2 eps) it predicts;
//  - collapses (Eq. 2): across slips (alpha derived from the joint psi1 and
//    alpha fitted), across Q, and across Delta in tau = t - t_s against
//    t - t_c (Figs. 1-2);
//  - the running exponent psi(tau) = -d ln K / d ln tau of every replica and
//    its mean over the Q = 1 replicas, the crossover time tau_x it gives
//    without a fit, and the early-regime criterion per replica
//    (running_exponent.hpp).
// Bins are fitted from tau_min = max(tau_min_factor * Delta, tau_min,
// quiet_factor * tau_last) on, tau_last being the end of the last slip the
// plate made during the replica (its <id>.json): the frozen spring's
// transient and the aftershocks stay out, the quiet relaxation is fitted.
// Fits are unweighted in log space (errors scaled by chi^2/dof): the samples
// in a bin are correlated, so their standard error would overstate the
// precision.
#include <string>

#include <nlohmann/json.hpp>

#include "granref/analysis/running_exponent.hpp"

namespace granref::analysis {

struct AnalyzeOptions {
  double tau_min = 10.0;
  double tau_min_factor = 2.0;
  double quiet_factor = 2.0;      // fit from quiet_factor x the end of the replica's last slip
  bool exclude_slipping = false;  // leave out every replica whose plate slipped again
  bool from_last_slip = false;    // fit K against tau' = tau - tau_last (the last slip during the replica as the origin)
  bool with_rotation = false;     // K is the translational plus the rotational kinetic energy (K + K_rot)
  CrossoverWindows windows;       // the running exponent psi(tau) and tau_x (running_exponent.hpp)
  // The backbone's K and the elastic energy's fluctuation sigma_U: the paper
  // (Figs. 3, 6) has them cross from a faster to a slower decay at tau_c ~
  // 7000, so their windows straddle that: the faster regime on [1e3, 3e3],
  // the slower on [1e4, 3e4] (a replica run to 3e4; half a decade each, the
  // estimator's own width). tau_b and tau_sigma are read from them by the
  // same fit-free estimator as tau_x.
  CrossoverWindows backbone_windows{1000, 3000, 1e4, 3e4};
  EarlyRegimeCriterion criterion; // the paper's early regime, judged on each replica's psi(tau)
};

// Reads <dir>/manifest.json and the replicas' bins; returns the summary and
// fills `table` with a plain-text table for the terminal.
nlohmann::json analyze_campaign(const std::string& dir, const AnalyzeOptions& options, std::string* table = nullptr);

}  // namespace granref::analysis
