// A graph build that ran into one of its limits (nodes, hyperarcs, memory,
// candidate splits, time): raised in Python as asmplan.LimitError.
#pragma once

#include <stdexcept>

namespace asmplan::python {

class LimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace asmplan::python
