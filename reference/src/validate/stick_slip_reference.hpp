#pragma once
// Reference data of the validate case stick_slip_short
// (granref/validate/stick_slip_case.hpp): granref's reference engine over
// t = 30000 from the case's start (t = 910.56000000000006). Written by
//   build/release/validation/accuracy/stick_slip_reference --write reference/src/validate/stick_slip_reference.hpp
// and by nothing else; review a change like code.
namespace granref::validation {
struct StickSlipReference {
  double duration;
  int n_slips;
  double mu_mean, mu_spread, rate;
};
constexpr StickSlipReference kStickSlipReference{30000, 35, 0.47903822097550658, 0.13538433222610183, 0.0011666666666666668};
}  // namespace granref::validation
