#pragma once
// One interface for every engine. An engine knows the box and the contact
// table and nothing of protocols or files; it turns positions and velocities
// into contact forces. Engines share the contact law (contact/) and nothing
// else: each finds pairs and applies the periodic images in its own code, so
// that a bug in one is caught by comparing it with the other.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "granref/contact/dispatch.hpp"
#include "granref/core/box.hpp"
#include "granref/core/params.hpp"
#include "granref/core/particles.hpp"
#include "granref/core/system.hpp"

namespace granref {

struct EngineConfig {
  Box box;
  contact::ContactModel model;
  double skin = default_skin;  // used by the cell-list engine only
  int threads = 1;    // OpenMP threads of the cell-list force loop; forces are bitwise the same for any count
};

class Engine {
 public:
  virtual ~Engine() = default;
  virtual const char* name() const = 0;
  // Overwrites p.f (and, with friction, the torques p.t) with the contact
  // forces at the current positions and velocities (contact/contact_law.hpp).
  // history: the state's contact histories; next receives the histories of
  // every pair in contact after this evaluation, in ascending pair order,
  // advanced by dt_history (0: the forces of the state, history not advanced).
  // Without friction next is left empty.
  virtual ForceSummary compute_forces(Particles& p, const ContactHistory& history, ContactHistory& next,
                                      double dt_history) = 0;
  // The same with no history: every contact taken as new, nothing kept.
  ForceSummary compute_forces(Particles& p) {
    ContactHistory none, next;
    return compute_forces(p, none, next, 0.0);
  }
  // Every interacting pair (i < j) currently in contact, in ascending order.
  virtual std::vector<std::pair<int, int>> contact_pairs(const Particles& p) = 0;
};

std::unique_ptr<Engine> make_engine(const std::string& kind, const EngineConfig& config);

}  // namespace granref
