// How many threads the parallel parts of core (the blocking relation) use:
// the machine's cores, or ASMPLAN_THREADS when it is set to a number from 1
// to 256 (results are the same for any count; tests compare them).
#pragma once

#include <string>

namespace asmplan {

unsigned workerThreads();

// What is wrong with ASMPLAN_THREADS, or "" when it is unset or valid.
std::string workerThreadsProblem();

}  // namespace asmplan
