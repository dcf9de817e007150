#include "core/scheduling/OnlinePolicy.hpp"

#include <algorithm>
#include <tuple>

namespace asmplan {

std::optional<int> onlineActions(const JoinIndex& joins, const MateRule& rule, MateCompletion& completion, int arms,
                                 std::span<const int> order, std::vector<WorkstationAction>* trace) {
  const AndOrGraph& g = joins.graph();
  const int n = g.partCount();
  std::vector<std::uint32_t> single(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) single[i] = static_cast<std::uint32_t>(g.findNode(PartSet::single(i)));
  std::vector<std::uint32_t> held, buffered;
  std::uint32_t progress = 0;
  std::size_t next = 0;
  int actions = 0;
  if (trace) trace->clear();
  auto act = [&](WorkstationAction::Kind k, std::uint32_t item) {
    ++actions;
    if (trace) trace->push_back({k, item});
  };
  auto move = [&](std::vector<std::uint32_t>& from, std::vector<std::uint32_t>& to, std::uint32_t x) {
    from.erase(std::find(from.begin(), from.end(), x));
    to.push_back(x);
  };
  // Puts down a held subassembly outside `keep`: the one in the fewest mates
  // the rule allows now (counting parts still to come), then the smallest,
  // then the highest node id.
  auto bufferHeld = [&](const std::span<const std::uint32_t> keep, const std::vector<std::uint32_t>& config) {
    const auto mates = completion.allowedMates(config, progress);
    auto uses = [&](std::uint32_t x) {
      int k = 0;
      for (std::uint32_t h : mates) {
        const auto kids = g.arcChildren(h);
        k += std::find(kids.begin(), kids.end(), x) != kids.end();
      }
      return k;
    };
    std::tuple<int, int, std::int64_t> best{};
    bool found = false;
    for (std::uint32_t x : held) {
      if (std::find(keep.begin(), keep.end(), x) != keep.end()) continue;
      const std::tuple<int, int, std::int64_t> rank{uses(x), g.nodeSize(x), -static_cast<std::int64_t>(x)};
      if (!found || rank < best) best = rank;
      found = true;
    }
    const auto x = static_cast<std::uint32_t>(-std::get<2>(best));
    move(held, buffered, x);
    act(WorkstationAction::Buffer, x);
  };
  const std::size_t guard = 16 * static_cast<std::size_t>(n) * static_cast<std::size_t>(n) + 64;
  while (!(next == order.size() && held.size() + buffered.size() == 1)) {
    if (static_cast<std::size_t>(actions) > guard) return std::nullopt;  // cannot happen: see the header
    std::vector<std::uint32_t> atHand = held;
    atHand.insert(atHand.end(), buffered.begin(), buffered.end());
    // The configuration as it stands: parts still to come are single.
    std::vector<std::uint32_t> config = atHand;
    for (std::size_t k = next; k < order.size(); ++k) config.push_back(single[order[k]]);
    bool chosen = false;
    std::tuple<int, int, std::uint32_t> best{};
    for (std::uint32_t h : completion.allowedMates(atHand, progress)) {
      const auto kids = g.arcChildren(h);
      std::vector<std::uint32_t> after;
      for (std::uint32_t b : config)
        if (std::find(kids.begin(), kids.end(), b) == kids.end()) after.push_back(b);
      after.push_back(g.arcParent(h));
      if (!completion.completable(after, rule.advance(progress))) continue;
      int missing = 0;
      for (std::uint32_t c : kids) missing += std::find(held.begin(), held.end(), c) == held.end();
      const std::tuple<int, int, std::uint32_t> rank{missing, g.arcWeight(h), h};
      if (!chosen || rank < best) best = rank;
      chosen = true;
    }
    if (chosen) {
      const std::uint32_t h = std::get<2>(best);
      const auto kids = g.arcChildren(h);
      if (std::get<0>(best) == 0) {
        for (std::uint32_t c : kids) held.erase(std::find(held.begin(), held.end(), c));
        held.push_back(g.arcParent(h));
        progress = rule.advance(progress);
        act(WorkstationAction::Mate, h);
        continue;
      }
      if (static_cast<int>(held.size()) == arms) bufferHeld(kids, config);
      for (std::uint32_t c : kids)
        if (std::find(buffered.begin(), buffered.end(), c) != buffered.end()) {
          move(buffered, held, c);
          act(WorkstationAction::Retrieve, c);
          break;
        }
      continue;
    }
    if (next == order.size()) return std::nullopt;  // stuck: nothing allowed, nothing to come
    if (static_cast<int>(held.size()) == arms) bufferHeld({}, config);
    held.push_back(single[order[next++]]);
    act(WorkstationAction::Acquire, held.back());
  }
  return actions;
}

}  // namespace asmplan
