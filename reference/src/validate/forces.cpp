#include "granref/protocol/state.hpp"
#include "granref/validate/forces.hpp"

#include <stdexcept>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/io/output.hpp"
#include "granref/protocol/cadence.hpp"
#include "granref/protocol/prepare.hpp"

namespace granref {

void write_forces_of_checkpoint(const std::string& checkpoint, const std::string& out, long long steps, long long every) {
  if (steps < 0 || every < 0) throw std::invalid_argument("forces: steps and every must be >= 0");
  Checkpoint c = load_checkpoint(checkpoint);
  System& s = c.system;
  const Params& P = c.params;
  auto engine = make_engine(P.integrate.engine, engine_config_for(s, P.integrate));
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  AtomicFile f(out);
  evaluate_forces(s, *engine);  // the state's forces, history not advanced
  write_forces_frame(f.out(), s);
  Cadence cadence(cfg.dt);
  cadence.every(every, [&](long long) { write_forces_frame(f.out(), s); });
  long long k = 0;
  cadence.run(k, steps, [&] { velocity_verlet_step(s, *engine, cfg); });
  f.commit();
}

}  // namespace granref
