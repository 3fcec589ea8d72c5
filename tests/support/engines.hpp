#pragma once
// The engines every shared test body runs on (OpenMM style: one body, all platforms).
#include <tuple>

#include "granref/engine/cell_list_engine.hpp"
#include "granref/engine/reference_engine.hpp"

namespace granref::test {
using EngineTypes = std::tuple<ReferenceEngine, CellListEngine>;
}
