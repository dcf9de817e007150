// A one-line progress display on stderr, only when stderr is a terminal;
// redrawn at most ten times a second and erased when done.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace asmplan::app {

class ProgressLine {
 public:
  explicit ProgressLine(std::string what) : what_(std::move(what)), enabled_(::isatty(STDERR_FILENO) == 1) {}
  ~ProgressLine() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
  }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  void update(const std::string& status) {
    const auto now = std::chrono::steady_clock::now();
    if (!enabled_ || (shown_ && now - last_ < std::chrono::milliseconds(100))) return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\r\033[K%s: %s", what_.c_str(), status.c_str());
    std::fflush(stderr);
  }

 private:
  std::string what_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace asmplan::app
