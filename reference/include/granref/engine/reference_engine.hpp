#pragma once
// The reference engine: every pair i < j, plain loops, minimum image by
// rounding. O(N^2), written to be checked by eye; the cell-list engine is
// tested against it.
#include "granref/engine/engine.hpp"

namespace granref {

class ReferenceEngine final : public Engine {
 public:
  explicit ReferenceEngine(const EngineConfig& config) : box_(config.box), model_(config.model) {}
  static constexpr const char* kind = "reference";  // make_engine() key
  const char* name() const override { return kind; }
  using Engine::compute_forces;
  ForceSummary compute_forces(Particles& p, const ContactHistory& history, ContactHistory& next,
                              double dt_history) override;
  std::vector<std::pair<int, int>> contact_pairs(const Particles& p) override;

 private:
  Box box_;
  contact::ContactModel model_;
};

}  // namespace granref
