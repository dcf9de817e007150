// A number written with a fixed count of decimals, for messages and notes.
#pragma once

#include <ios>
#include <sstream>
#include <string>

namespace asmplan {

inline std::string fixedText(double x, int digits = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << x;
  return s.str();
}

}  // namespace asmplan
