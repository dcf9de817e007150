// Write access to AndOrGraph's arrays, for the builder only.
#pragma once

#include "core/graph/AndOrGraph.hpp"

namespace asmplan {

class AndOrGraphAssembler {
 public:
  explicit AndOrGraphAssembler(AndOrGraph& g) : g_(g) {}
  int& words() { return g_.words_; }
  std::vector<std::uint64_t>& masks() { return g_.masks_; }
  std::vector<std::int16_t>& dof() { return g_.dof_; }
  std::vector<std::uint32_t>& arcBegin() { return g_.arcBegin_; }
  LargeArray<std::uint32_t>& childBegin() { return g_.childBegin_; }
  LargeArray<std::uint32_t>& children() { return g_.children_; }
  LargeArray<std::int32_t>& weight() { return g_.weight_; }
  LargeArray<std::uint16_t>& direction() { return g_.direction_; }
  LargeArray<std::uint8_t>& operation() { return g_.operation_; }
  LargeArray<std::uint8_t>& moving() { return g_.moving_; }

 private:
  AndOrGraph& g_;
};

}  // namespace asmplan
