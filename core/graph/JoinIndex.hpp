// Finds the hyperarc that joins a given set of subassemblies (AND/OR node
// ids) into their union, for the workstation searches that ask it millions
// of times. Binary hyperarcs come from a hash table built once; larger ones
// from the parent's hyperarc list. Also lists, per node, the hyperarcs
// that use it as a child.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/graph/AndOrGraph.hpp"

namespace asmplan {

class JoinIndex {
 public:
  explicit JoinIndex(const AndOrGraph& g);

  // The hyperarc whose children are exactly `children` (any order, at least
  // two), or -1 when no feasible operation makes that join.
  long long find(std::span<const std::uint32_t> children) const;

  struct Join {
    std::uint32_t hyperarc, parent;
  };
  // The binary join of a and b, if any; the hot path of the workstation search.
  const Join* findPair(std::uint32_t a, std::uint32_t b) const {
    if (slots_.empty()) return nullptr;
    const std::uint64_t key = pairKey(a, b);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t s = slotOf(key, mask);; s = (s + 1) & mask) {
      const Slot& x = slots_[s];
      if (x.key == key) return &x.join;
      if (x.key == kNoKey) return nullptr;
    }
  }

  // The hyperarcs that have node n among their children.
  std::span<const std::uint32_t> arcsWithChild(std::size_t n) const {
    return {withChild_.data() + childBegin_[n], childBegin_[n + 1] - childBegin_[n]};
  }

  const AndOrGraph& graph() const { return g_; }

 private:
  static constexpr std::uint64_t kNoKey = ~std::uint64_t{0};
  static std::uint64_t pairKey(std::uint32_t a, std::uint32_t b) {
    return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
  }
  static std::size_t slotOf(std::uint64_t key, std::size_t mask) {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 17) & mask;
  }
  struct Slot {
    std::uint64_t key = kNoKey;
    Join join{};
  };
  const AndOrGraph& g_;
  std::vector<Slot> slots_;  // open addressing over binary hyperarcs, keyed by (smaller id, larger id)
  std::vector<std::uint32_t> childBegin_, withChild_;         // node -> hyperarcs having it as a child
};

}  // namespace asmplan
