// A time limit for a long computation (--time-limit): the moment it ends,
// or none. Checked by the loops that can run long; what they found until
// then is reported as a partial result.
#pragma once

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

  bool limited() const { return end_.has_value(); }
  bool expired() const { return end_ && Clock::now() >= *end_; }
  double seconds() const { return seconds_; }  // the limit as given

 private:
  std::optional<Clock::time_point> end_;
  double seconds_ = 0;
};

}  // namespace asmplan
