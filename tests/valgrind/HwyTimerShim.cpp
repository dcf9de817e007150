// Preloaded under valgrind only (scripts/valgrind). Debian's libhwy, which
// the video libraries pull in, measures its timer's resolution with RDTSCP
// when it is loaded; valgrind 3.19 does not know that instruction and stops
// every asmplan run with SIGILL before main. This library answers in its
// place (the timer only serves libhwy's own benchmarks, never asmplan).
#include <cstdint>

namespace hwy::platform {
std::uint64_t TimerResolution() { return 1; }
}  // namespace hwy::platform
