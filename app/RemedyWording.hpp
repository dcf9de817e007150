// The command line's wording of core's remedies (core/support/Remedy.hpp):
// the command that reaches each, as "asmplan parts PRODUCT".
#pragma once

#include <string>

#include "core/support/Remedy.hpp"

namespace asmplan::app {

std::string commandLineRemedy(Remedy remedy, const std::string& subject);

}  // namespace asmplan::app
