// A time limit for a long computation (--time-limit): the moment it ends,
// or none, and optionally a flag that stops it at once. Checked by the loops
// that can run long; what they found until then is reported as a partial
// result.
#pragma once

#include <atomic>
#include <chrono>
#include <optional>

namespace asmplan {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  Deadline() = default;  // no limit
  // `seconds` from now; 0 or less: no limit.
  static Deadline in(double seconds) {
    Deadline d;
    if (seconds > 0) {
      d.seconds_ = seconds;
      d.end_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    }
    return d;
  }

  // The same deadline, which also expires as soon as *stop is true: an
  // interruption asked for from outside (Ctrl-C in the Python module).
  Deadline orWhen(const std::atomic<bool>* stop) const {
    Deadline d = *this;
    d.stop_ = stop;
    return d;
  }

  bool limited() const { return end_.has_value(); }
  bool stopped() const { return stop_ && stop_->load(std::memory_order_relaxed); }
  bool expired() const { return stopped() || (end_ && Clock::now() >= *end_); }
  double seconds() const { return seconds_; }  // the limit as given

 private:
  std::optional<Clock::time_point> end_;
  double seconds_ = 0;
  const std::atomic<bool>* stop_ = nullptr;
};

}  // namespace asmplan
