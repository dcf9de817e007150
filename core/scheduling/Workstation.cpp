#include "core/scheduling/Workstation.hpp"

#include <algorithm>
#include <bit>

namespace asmplan {

// Only mates and acquires are searched: the buffer and retrieve actions
// between two of them are implied. Any schedule can be rearranged so that,
// before each mate or acquire, it first buffers what it will not hold and
// then retrieves what that step needs: |H before Δ H after| actions, the
// fewest that change the held set. Retrieving a subassembly earlier than the
// mate that needs it gains nothing, nor does buffering one that could stay
// held. So a mate of children S from held set H keeps as much of H \ S as
// the free manipulators allow (each choice when there are several), and an
// acquire with every manipulator busy first buffers one held subassembly
// (each choice).

namespace {

constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
constexpr std::int32_t kNever = 0x3FFFFFFF;

}  // namespace

struct Workstation::State {
  std::uint32_t progress = 0;
  int held = 0, total = 0;
  std::uint32_t ids[64];  // held ascending, then the buffered ones ascending
  void sort() {
    std::sort(ids, ids + held);
    std::sort(ids + held, ids + total);
  }
};

struct Workstation::Move {
  WorkstationAction step;
  int cost = 0;      // the step plus the implied buffers and retrieves
  int consumed = 0;  // 1 for an acquire
};

std::string actionText(const AndOrGraph& g, const WorkstationAction& a) {
  switch (a.kind) {
    case WorkstationAction::Acquire: return "acquire " + g.nodeName(a.item);
    case WorkstationAction::Buffer: return "buffer " + g.nodeName(a.item);
    case WorkstationAction::Retrieve: return "retrieve " + g.nodeName(a.item);
    case WorkstationAction::Mate: {
      std::string s;
      for (std::uint32_t c : g.arcChildren(a.item)) s += (s.empty() ? "" : "|") + g.nodeName(c);
      return "mate " + s;
    }
  }
  return {};
}

Workstation::Workstation(const JoinIndex& joins, const MateRule& rule, int arms, std::size_t maxStates)
    : joins_(joins), g_(joins.graph()), rule_(rule), arms_(arms), maxStates_(maxStates), n_(g_.partCount()) {
  if (arms < 2 || arms > 8) throw std::invalid_argument("Workstation: arms must be 2 to 8");
  if (n_ > 64) throw WorkstationLimit("the workstation search handles products of up to 64 parts");
  // key: counter, held count, N node ids (kEmpty after the last), then the
  // parts to come, four per word.
  keyWords_ = 2 + static_cast<std::size_t>(n_) + (static_cast<std::size_t>(n_) + 3) / 4;
  for (int i = 0; i < n_; ++i) single_.push_back(static_cast<std::uint32_t>(g_.findNode(PartSet::single(i))));
}

// Calls f(next state, move) for every mate and acquire from s.
template <typename F>
void Workstation::forEachMove(const State& s, std::span<const int> rest, F&& f) const {
  State next;
  const std::span<const std::uint32_t> all(s.ids, static_cast<std::size_t>(s.total));
  auto isHeld = [&](std::uint32_t x) { return std::find(s.ids, s.ids + s.held, x) != s.ids + s.held; };
  auto mate = [&](std::uint32_t a, std::uint32_t parent, std::span<const std::uint32_t> children) {
    if (static_cast<int>(children.size()) > arms_ || !rule_.allows(a, all, s.progress)) return;
    auto joined = [&](std::uint32_t x) { return std::find(children.begin(), children.end(), x) != children.end(); };
    int retrieves = 0;
    for (std::uint32_t x : children) retrieves += !isHeld(x);
    std::uint32_t other[8];  // held and not joined
    int others = 0;
    for (int y = 0; y < s.held; ++y)
      if (!joined(s.ids[y])) other[others++] = s.ids[y];
    const int kept = std::min(others, arms_ - static_cast<int>(children.size()));
    for (unsigned m = 0; m < (1u << others); ++m) {
      if (std::popcount(m) != kept) continue;
      next.progress = rule_.advance(s.progress);
      next.held = 0;
      for (int y = 0; y < others; ++y)
        if (m >> y & 1) next.ids[next.held++] = other[y];
      next.ids[next.held++] = parent;
      next.total = next.held;
      for (int y = 0; y < s.total; ++y) {
        const std::uint32_t x = s.ids[y];
        if (joined(x) || std::find(next.ids, next.ids + next.held, x) != next.ids + next.held) continue;
        next.ids[next.total++] = x;
      }
      next.sort();
      f(next, Move{{WorkstationAction::Mate, a}, (others - kept) + retrieves + 1, 0});
    }
  };
  std::uint32_t kids[2];
  if (arms_ == 2 || g_.maxArity() == 2) {
    for (int x = 0; x < s.total; ++x)
      for (int y = x + 1; y < s.total; ++y)
        if (const JoinIndex::Join* j = joins_.findPair(s.ids[x], s.ids[y])) {
          kids[0] = s.ids[x];
          kids[1] = s.ids[y];
          mate(j->hyperarc, j->parent, {kids, 2});
        }
  } else {
    for (int x = 0; x < s.total; ++x)
      for (std::uint32_t a : joins_.arcsWithChild(s.ids[x])) {
        const auto ch = g_.arcChildren(a);
        if (ch[0] != s.ids[x]) continue;  // each hyperarc once, from its first child
        bool present = true;
        for (std::uint32_t y : ch) present = present && std::find(s.ids, s.ids + s.total, y) != s.ids + s.total;
        if (present) mate(a, g_.arcParent(a), ch);
      }
  }
  if (rest.empty()) return;
  // Acquire the next part; with every manipulator busy, buffer one first.
  const std::uint32_t part = single_[rest[0]];
  for (int drop = (s.held < arms_ ? -1 : 0); drop < (s.held < arms_ ? 0 : s.held); ++drop) {
    next.progress = s.progress;
    next.held = 0;
    for (int y = 0; y < s.held; ++y)
      if (y != drop) next.ids[next.held++] = s.ids[y];
    next.ids[next.held++] = part;
    next.total = next.held;
    for (int y = s.held; y < s.total; ++y) next.ids[next.total++] = s.ids[y];
    if (drop >= 0) next.ids[next.total++] = s.ids[drop];
    next.sort();
    f(next, Move{{WorkstationAction::Acquire, part}, drop >= 0 ? 2 : 1, 1});
  }
}

namespace {
std::uint64_t hashWords(const std::uint32_t* key, std::size_t n) {
  std::uint64_t h = 0;
  std::size_t i = 0;
  for (; i + 1 < n; i += 2) h = (h ^ (key[i] | (std::uint64_t{key[i + 1]} << 32))) * 0x9E3779B97F4A7C15ull;
  if (i < n) h = (h ^ key[i]) * 0x9E3779B97F4A7C15ull;
  return h ^ (h >> 29);
}
}  // namespace

void Workstation::grow() {
  const std::size_t cap = std::max<std::size_t>(1024, slots_.size() * 2);
  slots_.assign(cap, kEmpty);
  const std::size_t stride = keyWords_ + 1;
  for (std::uint32_t i = 0; i < size_; ++i) {
    std::size_t s = hashWords(&entries_[i * stride], keyWords_) & (cap - 1);
    while (slots_[s] != kEmpty) s = (s + 1) & (cap - 1);
    slots_[s] = i;
  }
}

// The memo entry's cost word for (s, rest), inserted (with kNever) when new.
std::uint32_t* Workstation::lookup(const State& s, std::span<const int> rest, bool& found) {
  std::uint32_t key[2 + 64 + 16];
  key[0] = s.progress;
  key[1] = static_cast<std::uint32_t>(s.held);
  std::copy(s.ids, s.ids + s.total, key + 2);
  std::fill(key + 2 + s.total, key + 2 + n_, kEmpty);
  std::uint32_t* tail = key + 2 + n_;
  std::fill(tail, key + keyWords_, 0);
  for (std::size_t i = 0; i < rest.size(); ++i)
    tail[i / 4] |= static_cast<std::uint32_t>(rest[i] + 1) << (8 * (i % 4));
  if (2 * (size_ + 1) > slots_.size()) grow();
  const std::size_t stride = keyWords_ + 1, mask = slots_.size() - 1;
  for (std::size_t h = hashWords(key, keyWords_) & mask;; h = (h + 1) & mask) {
    const std::uint32_t i = slots_[h];
    if (i == kEmpty) {
      slots_[h] = static_cast<std::uint32_t>(size_);
      entries_.insert(entries_.end(), key, key + keyWords_);
      entries_.push_back(static_cast<std::uint32_t>(kNever));
      ++size_;
      found = false;
      return &entries_[(size_ - 1) * stride + keyWords_];
    }
    if (std::equal(key, key + keyWords_, &entries_[i * stride])) {
      found = true;
      return &entries_[i * stride + keyWords_];
    }
  }
}

std::int32_t Workstation::costToGo(const State& s, std::span<const int> rest) {
  if (rest.empty() && s.total == 1) return s.ids[0] == 0 ? 0 : kNever;
  bool found = false;
  std::uint32_t* memo = lookup(s, rest, found);
  if (found) return static_cast<std::int32_t>(*memo);
  if (size_ > maxStates_)
    throw WorkstationLimit("the workstation search needs more than " + std::to_string(maxStates_) +
                           " states for one arrival order");
  const std::size_t index = size_ - 1;
  ++evaluated_;
  std::int32_t best = kNever;
  forEachMove(s, rest, [&](const State& next, const Move& m) {
    const std::int32_t c = costToGo(next, rest.subspan(static_cast<std::size_t>(m.consumed)));
    best = std::min(best, c + m.cost);
  });
  best = std::min(best, kNever);
  entries_[index * (keyWords_ + 1) + keyWords_] = static_cast<std::uint32_t>(best);  // entries_ may have moved
  return best;
}

std::optional<int> Workstation::leastActions(std::span<const int> order, std::vector<WorkstationAction>* trace) {
  if (static_cast<int>(order.size()) != n_) throw std::invalid_argument("Workstation: the order must name every part");
  if (size_ > maxStates_ / 2) {  // a cache: start afresh rather than fail the next order
    size_ = 0;
    entries_.clear();
    std::fill(slots_.begin(), slots_.end(), kEmpty);
  }
  State start;
  const std::int32_t best = costToGo(start, order);
  if (best >= kNever) return std::nullopt;
  if (trace) {
    // Follow the moves that keep the optimum, restoring the implied buffers
    // and retrieves from the held sets before and after each step.
    trace->clear();
    State s = start;
    std::span<const int> rest = order;
    std::int32_t left = best;
    while (left > 0) {
      bool moved = false;
      State chosen;
      Move how;
      forEachMove(s, rest, [&](const State& next, const Move& m) {
        if (moved) return;
        if (costToGo(next, rest.subspan(static_cast<std::size_t>(m.consumed))) + m.cost == left) {
          chosen = next;
          how = m;
          moved = true;
        }
      });
      std::vector<std::uint32_t> pre;  // held just before the step
      for (int y = 0; y < chosen.held; ++y) {
        const std::uint32_t x = chosen.ids[y];
        if (how.step.kind == WorkstationAction::Acquire ? x != how.step.item : x != g_.arcParent(how.step.item))
          pre.push_back(x);
      }
      if (how.step.kind == WorkstationAction::Mate)
        for (std::uint32_t c : g_.arcChildren(how.step.item)) pre.push_back(c);
      for (int y = 0; y < s.held; ++y)
        if (std::find(pre.begin(), pre.end(), s.ids[y]) == pre.end()) trace->push_back({WorkstationAction::Buffer, s.ids[y]});
      for (std::uint32_t x : pre)
        if (std::find(s.ids, s.ids + s.held, x) == s.ids + s.held) trace->push_back({WorkstationAction::Retrieve, x});
      trace->push_back(how.step);
      left -= how.cost;
      rest = rest.subspan(static_cast<std::size_t>(how.consumed));
      s = chosen;
    }
  }
  return best;
}

}  // namespace asmplan
