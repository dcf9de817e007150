#include "core/support/WorkerThreads.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

namespace asmplan {

namespace {

// The value of ASMPLAN_THREADS: 0 when unset, -1 when not a number from 1 to 256.
long requested() {
  const char* env = std::getenv("ASMPLAN_THREADS");
  if (!env) return 0;
  char* end = nullptr;
  const long n = std::strtol(env, &end, 10);
  return end != env && *end == '\0' && n >= 1 && n <= 256 ? n : -1;
}

}  // namespace

unsigned workerThreads() {
  const long n = requested();
  return n > 0 ? static_cast<unsigned>(n) : std::max(1u, std::thread::hardware_concurrency());
}

std::string workerThreadsProblem() {
  if (requested() >= 0) return "";
  return "ASMPLAN_THREADS is \"" + std::string(std::getenv("ASMPLAN_THREADS")) + "\", not a number from 1 to 256";
}

}  // namespace asmplan
