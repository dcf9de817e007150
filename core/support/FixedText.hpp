// Numbers and vectors written with a fixed count of decimals, for messages
// and notes.
#pragma once

#include <cmath>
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

// A direction or point as "[x, y, z]" with three decimals, tiny values as
// 0.000 (never -0.000): the form a user pastes into product.json. `V` has
// x(), y() and z() (an Eigen vector).
template <class V>
std::string vectorText(const V& v) {
  auto r = [](double x) { return fixedText(std::abs(x) < 5e-4 ? 0.0 : x, 3); };
  return "[" + r(v.x()) + ", " + r(v.y()) + ", " + r(v.z()) + "]";
}

}  // namespace asmplan
