// The restitution of Tsuji's damping on a Hertzian contact (docs/model.md
// "Hertz-Mindlin from material constants"): for contact.e = e, the dashpot
// alpha(e) sqrt(m_eff k) of pair granular (and of granref, to agree with it)
// gives tsuji_restitution(alpha(e)); Tsuji's fit is for alpha sqrt(2 m_eff k),
// which gives e. The dimensionless collision does not depend on E*, R*, m_eff
// or the speed, so one table holds for every pair.
//   ./build/release/validation/accuracy/tsuji_restitution
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "granref/contact/hertz_material.hpp"

int main() {
  std::printf("| contact.e | alpha(e) | restitution, alpha sqrt(m_eff k) (pair granular, granref) | clamped | with alpha sqrt(2 m_eff k) |\n");
  std::printf("|---|---|---|---|---|\n");
  for (double e : {0.3, 0.5, 0.7, 0.8, 0.9, 0.95}) {
    const double a = granref::contact::tsuji_alpha(e);
    std::printf("| %.2f | %.4f | %.4f | %.4f | %.4f |\n", e, a, granref::contact::tsuji_restitution(a, false),
                granref::contact::tsuji_restitution(a, true),
                granref::contact::tsuji_restitution(std::sqrt(2.0) * a, false));
  }
  return 0;
}
