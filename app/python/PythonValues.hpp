// Core values as Python sees them: a set of parts as its names, in product
// order; a big integer as a Python int, exact.
#pragma once

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "core/counting/Counts.hpp"
#include "core/model/Product.hpp"

namespace asmplan::python {

inline std::vector<std::string> partNames(const Product& p, const PartSet& s) {
  std::vector<std::string> out;
  s.forEach([&](int i) { out.push_back(p.parts[static_cast<std::size_t>(i)].name); });
  return out;
}

inline pybind11::int_ pythonInt(const BigInt& n) {
  return pybind11::reinterpret_steal<pybind11::int_>(PyLong_FromString(n.str().c_str(), nullptr, 10));
}

}  // namespace asmplan::python
