// The worker threads of a command: ASMPLAN_THREADS when it is set to a
// number from 1 to 256, else one per processor (core's default). Read here,
// in app only; core takes the count as an argument.
#pragma once

#include <string>

namespace asmplan::app {

unsigned threadCount();

// What is wrong with ASMPLAN_THREADS, or "" when it is unset or valid.
std::string threadCountProblem();

}  // namespace asmplan::app
