// A set of parts as Python sees it: their names, in product order.
#pragma once

#include <string>
#include <vector>

#include "core/model/Product.hpp"

namespace asmplan::python {

inline std::vector<std::string> partNames(const Product& p, const PartSet& s) {
  std::vector<std::string> out;
  s.forEach([&](int i) { out.push_back(p.parts[static_cast<std::size_t>(i)].name); });
  return out;
}

}  // namespace asmplan::python
