#include "granref/validate/hertz_impact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <boost/numeric/odeint.hpp>

#include "granref/contact/hertz.hpp"

namespace granref::validation {

double hertz_restitution(double k_n, double eta, double m_eff, double d, double v) {
  if (!(k_n > 0.0 && m_eff > 0.0 && d > 0.0 && v > 0.0 && eta >= 0.0))
    throw std::invalid_argument("hertz_restitution: needs k_n, m_eff, d, v > 0 and eta >= 0");
  using State = std::array<double, 2>;  // delta, delta'
  auto rhs = [&](const State& y, State& dy, double) {
    const double delta = std::max(y[0], 0.0);
    dy[0] = y[1];
    dy[1] = -std::sqrt(delta / d) * (k_n * delta + eta * y[1]) / m_eff;
  };
  const double h = contact::hertz_contact_time(k_n, d, m_eff, v) / 2e5;
  boost::numeric::odeint::runge_kutta4<State> rk;
  State y{0.0, v};
  double t = 0.0;
  // The damped contact is shorter than the undamped one: 10 of its times bound it.
  for (long long k = 0; k < 2000000; ++k) {
    const State before = y;
    rk.do_step(rhs, y, t, h);
    t += h;
    if (k > 10 && y[0] < 0.0) {
      const double f = before[0] / (before[0] - y[0]);
      return -(before[1] + f * (y[1] - before[1])) / v;
    }
  }
  throw std::runtime_error("hertz_restitution: the contact did not end within 10 undamped contact times");
}

}  // namespace granref::validation
