#pragma once
// Rattlers and backbone (docs/protocol.md "Rattlers and backbone"; decision, since the paper
// says only "not in permanent contact"):
//  - a contact is persistent if it is present in at least `persistence` of
//    the samples taken over a window W;
//  - the backbone is what survives iterative removal of grains with fewer
//    than `min_contacts` (= d + 1 = 4) persistent contacts; removing a grain
//    takes its contacts away from its neighbours, which may then fall below
//    the limit in turn (the cascade runs to a fixed point);
//  - plate grains are never removed and count as contacts of the grains
//    touching them: the plates anchor the backbone;
//  - every grain removed is a rattler.
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "granref/core/particles.hpp"
#include "granref/core/system.hpp"

namespace granref {

// Counts, pair by pair, in how many samples of the window a contact was present.
class PersistentContacts {
 public:
  void add_sample(const std::vector<std::pair<int, int>>& contacts);
  int n_samples() const { return n_samples_; }
  // Pairs present in at least `persistence` of the samples (ascending order).
  std::vector<std::pair<int, int>> persistent(double persistence) const;
  void clear() { counts_.clear(); n_samples_ = 0; }
  // For a checkpoint: (pair key, count) in ascending key order, and back.
  std::vector<std::pair<std::uint64_t, int>> counts() const;
  void restore(const std::vector<std::pair<std::uint64_t, int>>& counts, int n_samples);

 private:
  std::unordered_map<std::uint64_t, int> counts_;
  int n_samples_ = 0;
};

// is_rattler[i] for every particle (always 0 for plate grains).
std::vector<int> classify_rattlers(const std::vector<Body>& body, const std::vector<std::pair<int, int>>& persistent,
                                   int min_contacts);

struct RattlerStats {
  int n_rattlers = 0;
  double fraction = 0.0;   // of the mobile grains
  int n_changed = 0;       // grains whose status differs from the previous classification
  double jaccard = 1.0;    // |R_prev & R| / |R_prev | R| (1 when both are empty)
};
RattlerStats compare_classifications(const std::vector<int>& previous, const std::vector<int>& current,
                                     std::size_t n_grains);

// Multiplies every rattler's velocity by Q (docs/protocol.md "Replicas"); nothing
// else changes, so the rattlers' kinetic energy scales by Q^2 exactly up to rounding.
void rescale_rattlers(System& s, const std::vector<int>& is_rattler, double Q);

// Which grains of a classification a sum runs over.
enum class GrainSet { backbone = 0, rattlers = 1 };
// Translational kinetic energy of the rattlers or of the backbone's grains.
double kinetic_energy_of(const System& s, const std::vector<int>& is_rattler, GrainSet which);
// Rotational kinetic energy (sum I |w|^2 / 2) of the rattlers or of the backbone's grains.
double rotational_energy_of(const System& s, const std::vector<int>& is_rattler, GrainSet which);

// Elastic energy k_n delta^2 / 2 of the contacts among backbone grains and
// plate grains (a contact with a rattler is not part of the backbone), plus,
// with friction, their tangential springs' k_t |xi|^2 / 2 (s.history).
double backbone_elastic_energy(const System& s, const std::vector<std::pair<int, int>>& contacts,
                               const std::vector<int>& is_rattler);

}  // namespace granref
