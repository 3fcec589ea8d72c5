#include "granref/protocol/forces.hpp"

#include <stdexcept>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/io/output.hpp"
#include "granref/scene/stick_slip.hpp"

namespace granref {

void write_forces_of_checkpoint(const std::string& checkpoint, const std::string& out, long long steps, long long every) {
  if (steps < 0 || every < 0) throw std::invalid_argument("forces: steps and every must be >= 0");
  Checkpoint c = read_checkpoint(checkpoint);
  System& s = c.system;
  const Params& P = c.params;
  auto engine = make_engine(P.integrate.engine, engine_config_for(s, P.integrate));
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  AtomicFile f(out);
  evaluate_forces(s, *engine);  // the state's forces, history not advanced
  write_forces_frame(f.out(), s);
  for (long long k = 1; k <= steps; ++k) {
    velocity_verlet_step(s, *engine, cfg);
    if (every > 0 && k % every == 0) write_forces_frame(f.out(), s);
  }
  f.commit();
}

}  // namespace granref
