// Progress of a long step on stderr. On a terminal, one line redrawn at most
// ten times a second and erased when done; otherwise (a log, a pipe) a line
// of its own once the step has run 10 s, then every 30 s, so that a long run
// says what it is doing without filling a log with short ones.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace asmplan::app {

class ProgressLine {
 public:
  explicit ProgressLine(std::string what)
      : what_(std::move(what)), terminal_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}
  ~ProgressLine() {
    if (shown_ && terminal_) std::fprintf(stderr, "\r\033[K");
  }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // `done` in [0, 1], when known, adds the time left at the rate so far.
  void update(const std::string& status, double done = -1) {
    using namespace std::chrono;
    const auto now = steady_clock::now();
    const double ran = duration<double>(now - start_).count();
    if (terminal_ ? shown_ && now - last_ < milliseconds(100) : ran < (shown_ ? duration<double>(last_ - start_).count() + 30 : 10))
      return;
    last_ = now;
    shown_ = true;
    std::string left;
    if (done > 0.02 && done < 1) left = ", about " + seconds(ran * (1 - done) / done) + " left";
    if (terminal_)
      std::fprintf(stderr, "\r\033[K%s: %s%s", what_.c_str(), status.c_str(), left.c_str());
    else
      std::fprintf(stderr, "asmplan: %s: %s (%s so far%s)\n", what_.c_str(), status.c_str(), seconds(ran).c_str(),
                   left.c_str());
    std::fflush(stderr);
  }

 private:
  static std::string seconds(double s) {
    const long n = static_cast<long>(s + 0.5);
    return n < 120 ? std::to_string(n) + " s" : std::to_string((n + 30) / 60) + " min";
  }

  std::string what_;
  bool terminal_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_{};
};

}  // namespace asmplan::app
