#include "app/StopSignal.hpp"

#include <atomic>
#include <csignal>

namespace asmplan::app {

namespace {

std::atomic<int> received{0};
extern "C" void onStopSignal(int sig) { received = sig; }

}  // namespace

void catchStopSignals() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}
bool stopRequested() { return received != 0; }
int stopSignal() { return received; }

}  // namespace asmplan::app
