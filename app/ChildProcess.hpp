// Runs another asmplan command as a child process, as `asmplan batch` runs
// each stage of a product: its standard output and error into files, with a
// time limit, and what it cost (wall time, peak memory). A stage that
// crashes, runs out of memory or hangs stops only itself.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace asmplan::app {

struct ChildOutcome {
  int exitCode = -1;      // -1 when a signal ended it
  int signal = 0;         // the signal that ended it, 0 when it exited
  bool timedOut = false;  // ended by us at the time limit
  bool stopped = false;   // ended by us because this process was asked to stop (app/StopSignal)
  double seconds = 0;
  std::uint64_t peakBytes = 0;  // its largest resident set
};

// Runs `binary` with `arguments` (argv[1...]); standard output to `out`,
// standard error appended to `err`, standard input from /dev/null.
// timeoutSeconds 0: none; at the limit it gets SIGTERM, then SIGKILL 5 s
// later. When this process is asked to stop (Ctrl-C), so is the child.
// Throws InputError when the child cannot be started.
ChildOutcome runChild(const std::filesystem::path& binary, const std::vector<std::string>& arguments,
                      const std::filesystem::path& out, const std::filesystem::path& err, double timeoutSeconds);

// The asmplan binary this process runs (/proc/self/exe).
std::filesystem::path asmplanBinary();

}  // namespace asmplan::app
