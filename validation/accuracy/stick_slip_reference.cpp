// The reference data of the validate case stick_slip_short
// (granref/validate/stick_slip_case.hpp): granref's reference engine drives
// the case's start for 5 times the case's duration; the statistics it finds
// are printed, and with --write written as the C++ header the case compiles
// in (17 significant digits). Only --write changes the file; review the
// diff like code.
//
//   build/release/validation/accuracy/stick_slip_reference [--write reference/src/validate/stick_slip_reference.hpp]
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "granref/io/output.hpp"
#include "granref/validate/stick_slip_case.hpp"

using namespace granref;
using namespace granref::validation;

int main(int argc, char** argv) {
  std::string write;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--write" && k + 1 < argc) write = argv[++k];
    else { std::fprintf(stderr, "usage: %s [--write HEADER]\n", argv[0]); return 2; }
  }
  const Params P = stick_slip_case_params();
  const System s0 = stick_slip_case_start(P);
  const long long steps = std::llround(5.0 * kStickSlipDuration / P.integrate.dt);
  const auto path = drive_on_engine("reference", s0, P, steps, kStickSlipEvery);
  const StickSlipStatistics st = stick_slip_statistics(path, s0, P);
  fmt::print("start t = {:.17g}; over t = {:.17g}: {} slips of S >= {} d, F_before/(p Lx Ly) {:.17g} +- {:.17g} "
             "(spread), rate {:.17g}\n",
             s0.t, st.duration, st.n_slips, kStickSlipMinSize, st.mu_mean, st.mu_spread, st.rate);
  if (write.empty()) return 0;
  const std::string header = fmt::format(R"(#pragma once
// Reference data of the validate case stick_slip_short
// (granref/validate/stick_slip_case.hpp): granref's reference engine over
// t = {0:.17g} from the case's start (t = {1:.17g}). Written by
//   build/release/validation/accuracy/stick_slip_reference --write reference/src/validate/stick_slip_reference.hpp
// and by nothing else; review a change like code.
namespace granref::validation {{
struct StickSlipReference {{
  double duration;
  int n_slips;
  double mu_mean, mu_spread, rate;
}};
constexpr StickSlipReference kStickSlipReference{{{0:.17g}, {2}, {3:.17g}, {4:.17g}, {5:.17g}}};
}}  // namespace granref::validation
)",
                                         st.duration, s0.t, st.n_slips, st.mu_mean, st.mu_spread, st.rate);
  write_file_atomic(write, header);
  fmt::print("wrote {}\n", write);
  return 0;
}
