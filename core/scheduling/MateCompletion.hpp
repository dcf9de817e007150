// Whether a plan representation can still finish the product from a
// configuration, with mates of at most M subassemblies (concepts §6). The
// buffer is unbounded, so this does not depend on the arrival order: it is
// asked once to say why no order can be completed, and by the online policy
// to avoid mates that lead to a dead end.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/graph/JoinIndex.hpp"
#include "core/scheduling/MateRule.hpp"

namespace asmplan {

class MateCompletion {
 public:
  MateCompletion(const JoinIndex& joins, const MateRule& rule, int arms, std::size_t maxConfigurations);

  // The mates the rule allows among `blocks` (node ids of subassemblies that
  // exist), each with at most `arms` children: hyperarc ids, ascending.
  std::vector<std::uint32_t> allowedMates(std::span<const std::uint32_t> blocks, std::uint32_t progress) const;

  // Whether the rule can join `blocks` (covering every part) into the product.
  // Throws WorkstationLimit past maxConfigurations memoised configurations.
  bool completable(std::vector<std::uint32_t> blocks, std::uint32_t progress);

  // After completable() returned false from the single parts: the dead end
  // reached with the fewest subassemblies, as node ids.
  const std::vector<std::uint32_t>& deadEnd() const { return deadEnd_; }

 private:
  struct KeyHash {
    std::size_t operator()(const std::vector<std::uint32_t>& k) const;
  };
  const JoinIndex& joins_;
  const MateRule& rule_;
  int arms_;
  std::size_t max_;
  std::unordered_map<std::vector<std::uint32_t>, bool, KeyHash> memo_;
  std::vector<std::uint32_t> deadEnd_;
};

}  // namespace asmplan
