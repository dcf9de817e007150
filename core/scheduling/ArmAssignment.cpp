#include "core/scheduling/ArmAssignment.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace asmplan {

namespace {

constexpr std::int64_t kFree = -1;

int freeArm(const std::vector<std::int64_t>& held, const std::string& what) {
  for (std::size_t a = 0; a < held.size(); ++a)
    if (held[a] == kFree) return static_cast<int>(a);
  throw std::invalid_argument(what + ": every arm is busy");
}

int armHolding(const std::vector<std::int64_t>& held, std::uint32_t node, const std::string& what) {
  for (std::size_t a = 0; a < held.size(); ++a)
    if (held[a] == static_cast<std::int64_t>(node)) return static_cast<int>(a);
  throw std::invalid_argument(what + ": no arm holds n" + std::to_string(node));
}

}  // namespace

std::vector<std::vector<int>> assignArms(const AndOrGraph& g, std::span<const WorkstationAction> trace, int arms) {
  std::vector<std::int64_t> held(static_cast<std::size_t>(std::max(arms, 0)), kFree);
  std::vector<std::vector<int>> out;
  out.reserve(trace.size());
  for (const auto& a : trace) {
    const std::string what = actionText(g, a);
    switch (a.kind) {
      case WorkstationAction::Acquire:
      case WorkstationAction::Retrieve: {
        const int arm = freeArm(held, what);
        held[static_cast<std::size_t>(arm)] = a.item;
        out.push_back({arm});
        break;
      }
      case WorkstationAction::Buffer: {
        const int arm = armHolding(held, a.item, what);
        held[static_cast<std::size_t>(arm)] = kFree;
        out.push_back({arm});
        break;
      }
      case WorkstationAction::Mate: {
        std::vector<int> used;
        for (std::uint32_t c : g.arcChildren(a.item)) {
          const int arm = armHolding(held, c, what);
          used.push_back(arm);
          held[static_cast<std::size_t>(arm)] = kFree;  // a child held twice cannot be found twice
        }
        std::sort(used.begin(), used.end());
        held[static_cast<std::size_t>(used.front())] = g.arcParent(a.item);
        out.push_back(used);
        break;
      }
    }
  }
  return out;
}

}  // namespace asmplan
