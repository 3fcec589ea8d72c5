#pragma once
// Factories of the Boost.Odeint-backed integrators (private to integrate/).
#include <memory>

#include "granref/integrate/integrator.hpp"

namespace granref {

std::unique_ptr<Integrator> make_rk4(const StepConfig& config);
std::unique_ptr<Integrator> make_dopri5(const StepConfig& config, double tolerance);
std::unique_ptr<Integrator> make_rkn_sb3a(const StepConfig& config);

}  // namespace granref
