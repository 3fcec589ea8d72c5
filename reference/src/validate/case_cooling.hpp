#pragma once
// The cases of `granref validate` kept in files of their own (cases.cpp
// registers them).
#include <string>

#include "granref/validate/validate.hpp"

namespace granref::validation {

CaseResult homogeneous_cooling(Code& code, const std::string& dir);

}  // namespace granref::validation
