#include "core/scheduling/MateCompletion.hpp"

#include <algorithm>

#include "core/scheduling/Workstation.hpp"

namespace asmplan {

std::size_t MateCompletion::KeyHash::operator()(const std::vector<std::uint32_t>& k) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::uint32_t x : k) {
    h ^= x;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 31;
  }
  return static_cast<std::size_t>(h);
}

MateCompletion::MateCompletion(const JoinIndex& joins, const MateRule& rule, int arms, std::size_t maxConfigurations)
    : joins_(joins), rule_(rule), arms_(arms), max_(maxConfigurations) {}

std::vector<std::uint32_t> MateCompletion::allowedMates(std::span<const std::uint32_t> blocks,
                                                        std::uint32_t progress) const {
  const AndOrGraph& g = joins_.graph();
  std::vector<std::uint32_t> out;
  for (std::uint32_t b : blocks)
    for (std::uint32_t h : joins_.arcsWithChild(b)) {
      const auto kids = g.arcChildren(h);
      if (kids[0] != b) continue;  // each hyperarc once: from its first child
      if (static_cast<int>(kids.size()) > arms_) continue;
      bool present = true;
      for (std::uint32_t c : kids) present = present && std::find(blocks.begin(), blocks.end(), c) != blocks.end();
      if (present && rule_.allows(h, blocks, progress)) out.push_back(h);
    }
  std::sort(out.begin(), out.end());
  return out;
}

bool MateCompletion::completable(std::vector<std::uint32_t> blocks, std::uint32_t progress) {
  if (blocks.size() == 1) return true;
  std::sort(blocks.begin(), blocks.end());
  std::vector<std::uint32_t> key = blocks;
  key.push_back(progress);
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  if (memo_.size() >= max_)
    throw WorkstationLimit("deciding whether the plan representation can finish the product needs more than " +
                           std::to_string(max_) + " configurations");
  bool ok = false;
  const AndOrGraph& g = joins_.graph();
  for (std::uint32_t h : allowedMates(blocks, progress)) {
    std::vector<std::uint32_t> next;
    const auto kids = g.arcChildren(h);
    for (std::uint32_t b : blocks)
      if (std::find(kids.begin(), kids.end(), b) == kids.end()) next.push_back(b);
    next.push_back(g.arcParent(h));
    if (completable(std::move(next), rule_.advance(progress))) {
      ok = true;
      break;
    }
  }
  if (!ok && (deadEnd_.empty() || blocks.size() < deadEnd_.size())) deadEnd_ = blocks;
  memo_.emplace(std::move(key), ok);
  return ok;
}

}  // namespace asmplan
