#include "app/StopSignal.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <thread>

#include <pthread.h>

#include "core/support/TemporaryOutput.hpp"

namespace asmplan::app {

namespace {

std::atomic<int> received{0};
std::atomic<bool> cooperative{false};

sigset_t stopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

void watch() {
  const sigset_t set = stopSignals();
  for (;;) {
    int sig = 0;
    if (sigwait(&set, &sig) != 0) continue;
    if (cooperative && received == 0) {
      received = sig;  // the command stops at its next safe point
      continue;
    }
    removeTemporariesBeforeExit();
    std::_Exit(128 + sig);
  }
}

}  // namespace

void installStopHandling() {
  const sigset_t set = stopSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);  // inherited by every thread started later
  std::thread(watch).detach();
}

void catchStopSignals() { cooperative = true; }
bool stopRequested() { return received != 0; }
int stopSignal() { return received; }

}  // namespace asmplan::app
