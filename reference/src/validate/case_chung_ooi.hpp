#pragma once
// The Chung-Ooi benchmarks (case_chung_ooi.cpp; cases.cpp registers them).
#include <string>

#include "granref/validate/validate.hpp"

namespace granref::validation {

// Chung & Ooi's test 1 to 8 on code, work files under dir (and dir/points.tsv).
CaseResult chung_ooi(int test, Code& code, const std::string& dir);

}  // namespace granref::validation
