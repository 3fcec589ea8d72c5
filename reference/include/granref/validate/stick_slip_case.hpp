#pragma once
// The validate case `stick_slip_short` (docs/validation-of-other-codes.md):
// the packing cases' 60-grain stick-slip cell (8 x 4, plates of 32 spheres,
// mu = 0.5, gamma_t = 0, one gamma_n), driven at V_d = 0.01 from the end
// t_s of its first slip of S >= 1 d, every contact new. From the top
// plate's path, sampled every 20 steps (0.1 time), the slip detector of the
// driven run finds the slips, and two statistics are formed over the slips
// of S >= 1 d: the macroscopic friction at slip onset, F_before / (p Lx Ly)
// (mean and slip-to-slip spread), and the slip rate (their number over the
// duration). The expected values are those of granref's reference engine
// over a run 5 times as long from the same state (stick_slip_reference.hpp).
#include <vector>

#include "granref/core/params.hpp"
#include "granref/core/system.hpp"
#include "granref/validate/validate.hpp"

namespace granref::validation {

constexpr double kStickSlipDuration = 6000.0;      // of the code's run
constexpr long long kStickSlipEvery = 20;          // steps between samples of the plate
constexpr double kStickSlipMinSize = 1.0;          // S of the slips counted, in d

Params stick_slip_case_params();

// The case's start: the cell prepared on the reference engine, driven on the
// cell-list engine to the end of its first slip of S >= kStickSlipMinSize,
// its contact histories cleared.
System stick_slip_case_start(const Params& P);

struct StickSlipStatistics {
  double duration = 0.0;       // of the path
  int n_slips = 0;             // slips of S >= kStickSlipMinSize that ended within it
  double mu_mean = 0.0;        // mean of F_before / (p Lx Ly) over them
  double mu_spread = 0.0;      // their standard deviation (n - 1)
  double rate = 0.0;           // n_slips / duration
};
StickSlipStatistics stick_slip_statistics(const std::vector<PlateSample>& path, const System& start, const Params& P);

CaseResult stick_slip_short(Code& code, const std::string& dir);

}  // namespace granref::validation
