#include "granref/engine/engine.hpp"

#include <stdexcept>

#include "granref/engine/cell_list_engine.hpp"
#include "granref/engine/reference_engine.hpp"

namespace granref {

std::unique_ptr<Engine> make_engine(const std::string& kind, const EngineConfig& config) {
  if (kind == "reference") return std::make_unique<ReferenceEngine>(config);
  if (kind == "cell_list") return std::make_unique<CellListEngine>(config);
  throw std::invalid_argument("unknown engine '" + kind + "' (accepted: reference, cell_list)");
}

}  // namespace granref
