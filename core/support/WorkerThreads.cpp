#include "core/support/WorkerThreads.hpp"

#include <algorithm>
#include <thread>

namespace asmplan {

unsigned machineThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace asmplan
