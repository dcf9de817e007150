#include "app/ThreadCount.hpp"

#include <cstdlib>

#include "core/support/WorkerThreads.hpp"

namespace asmplan::app {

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

unsigned threadCount() {
  const long n = requested();
  return n > 0 ? static_cast<unsigned>(n) : machineThreads();
}

std::string threadCountProblem() {
  if (requested() >= 0) return "";
  return "ASMPLAN_THREADS is \"" + std::string(std::getenv("ASMPLAN_THREADS")) + "\", not a number from 1 to 256";
}

}  // namespace asmplan::app
