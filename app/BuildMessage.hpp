// A graph build's outcome in the command line's words: core's message, with
// the option that raises the limit it met, as "(--max-splits)".
#pragma once

#include <string>

#include "core/graph/AndOrGraphBuilder.hpp"

namespace asmplan::app {

// The option is named where the message ends on the limit: a refusal up
// front, and the memory budget. A limit met while building is followed by
// the command's own advice on raising the limits, so it is not named twice.
std::string buildMessage(const BuildResult& built);

}  // namespace asmplan::app
