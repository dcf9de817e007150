// The error channel for bad input: a file, the place in it, and what is wrong.
// Loaders throw it; the app prints message() and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace asmplan {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string place, std::string reason)
      : std::runtime_error(compose(file, place, reason)),
        file_(std::move(file)),
        place_(std::move(place)),
        reason_(std::move(reason)) {}

  const std::string& file() const { return file_; }
  // A JSON path ("parts[2].mesh"), "line 3, column 7", or a command-line option.
  const std::string& place() const { return place_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string compose(const std::string& file, const std::string& place,
                             const std::string& reason) {
    std::string m = file;
    if (!place.empty()) m += (m.empty() ? "" : ": ") + place;
    return m + (m.empty() ? "" : ": ") + reason;
  }
  std::string file_, place_, reason_;
};

}  // namespace asmplan
