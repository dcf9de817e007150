#include "core/search/GreedyDisassembly.hpp"

#include <algorithm>
#include <map>
#include <unordered_set>
#include <vector>

#include "core/model/Connectivity.hpp"
#include "core/feasibility/Interlock.hpp"

namespace asmplan {

namespace {

class Greedy {
 public:
  Greedy(const ProductAnalysis& a, const std::vector<PartSet>& whole)
      : a_(a), p_(a.product()), b_(*a.blocking()), adj_(p_.adjacency()), whole_(whole) {}

  enum class Outcome { Apart, Stuck, Unknown };

  // Whether `s` comes apart by such moves: depth first, the smallest moves
  // first (the first path is the greedy one), sets already decided
  // remembered; Unknown once kBudget sets were tried.
  Outcome apart(const PartSet& s) {
    if (s.count() <= 1 || apart_.count(s)) return Outcome::Apart;
    if (stuck_.count(s)) return Outcome::Stuck;
    if (++tried_ > kBudget) return Outcome::Unknown;
    std::vector<PartSet> moves;
    auto consider = [&](const PartSet& c) {
      if (c != s && std::find(moves.begin(), moves.end(), c) == moves.end() && separable(c, s.minus(c)))
        moves.push_back(c);
    };
    s.forEach([&](int q) {
      for (int d = 0; d < b_.directionCount(); ++d) {
        const PartSet c = closure(PartSet::single(q), s, d);
        consider(c);
        // A move that would leave parts hanging on nothing takes them along
        // (a gland on its casing): the same move with them, if it stays free.
        if (const PartSet rest = s.minus(c); rest.any() && !connectedSet(adj_, rest))
          consider(closure(c | outsideLargestPiece(rest), s, d));
      }
    });
    std::stable_sort(moves.begin(), moves.end(), [](const PartSet& a, const PartSet& b) { return a.count() < b.count(); });
    if (moves.empty() && deadEnd_.none()) deadEnd_ = s;
    for (const PartSet& c : moves) {
      const Outcome one = apart(c);
      if (one == Outcome::Unknown) return one;
      if (one == Outcome::Stuck) continue;
      const Outcome other = apart(s.minus(c));
      if (other == Outcome::Unknown) return other;
      if (other == Outcome::Apart) {
        apart_.insert(s);
        return Outcome::Apart;
      }
    }
    stuck_.insert(s);
    return Outcome::Stuck;
  }

  // The first set met that no move splits (the greedy path's end).
  const PartSet& deadEnd() const { return deadEnd_; }
  long tried() const { return tried_; }

  // What holds the stuck set `s` together, part by part.
  std::string why(const PartSet& s) const {
    std::string out;
    // Moves that are free but leave a side in pieces (or unstable).
    int moves = 0;
    s.forEach([&](int q) {
      for (int d = 0; d < b_.directionCount() && moves < kListed; ++d) {
        const PartSet c = closure(PartSet::single(q), s, d);
        if (c == s || c.lowest() != q || c.count() > 3) continue;
        const PartSet rest = s.minus(c);
        std::string what;
        if (!connectedSet(adj_, rest)) {
          const PartSet hanging = outsideLargestPiece(rest);
          what = p_.partSetName(hanging) + " would hang on nothing (no liaison to the rest)" + takenAlong(hanging, c, s, d);
        } else if (!connectedSet(adj_, c)) {
          what = "it is not connected by liaisons";
        } else if (const SplitOverride* o = a_.feasibility().overrideFor(c, rest); o && !o->feasible) {
          what = "product.json declares that split infeasible" + (o->reason.empty() ? "" : " (" + o->reason + ")");
        } else if (!separable(c, rest)) {
          what = "one side would not stand (declared unstable, or falling under gravity)";
        } else {
          continue;
        }
        out += "; " + p_.partSetName(c) + " can leave along " + a_.directions().names[static_cast<std::size_t>(d)] +
               ", but " + what;
        ++moves;
        return;
      }
    });
    // The parts that cannot leave at all, fewest blockers first.
    std::vector<std::pair<int, int>> held;  // blockers, part
    s.forEach([&](int q) {
      PartSet by;
      for (int d = 0; d < b_.directionCount(); ++d) by |= b_.blockers(d, q) & s;
      held.push_back({by.count(), q});
    });
    std::sort(held.begin(), held.end());
    int listed = 0;
    for (const auto& [n, q] : held) {
      if (listed == kListed) break;
      bool anyFree = false;
      for (int d = 0; d < b_.directionCount() && !anyFree; ++d) anyFree = (b_.blockers(d, q) & s).none();
      if (anyFree) continue;
      std::map<int, std::vector<int>> dirsBy;  // blocker -> directions
      for (int d = 0; d < b_.directionCount(); ++d) (b_.blockers(d, q) & s).forEach([&](int j) { dirsBy[j].push_back(d); });
      std::string by;
      for (const auto& [j, dirs] : dirsBy)
        by += (by.empty() ? "" : ", ") + p_.parts[static_cast<std::size_t>(j)].name + " along " + directionsText(dirs);
      out += "; " + p_.parts[static_cast<std::size_t>(q)].name + " is held by " + by;
      ++listed;
    }
    return out.empty() ? out : out.substr(2);
  }

 private:
  static constexpr int kListed = 2;
  static constexpr long kBudget = 5000;

  // Why the hanging parts cannot go along with the move: what blocks them
  // that way, and the entries of the top-level "leaves" that would declare
  // a way out the straight test cannot see.
  std::string takenAlong(const PartSet& hanging, const PartSet& c, const PartSet& s, int d) const {
    const PartSet others = s.minus(c).minus(hanging);
    PartSet by;
    hanging.forEach([&](int h) { by |= b_.blockers(d, h) & others; });
    if (by.none()) return "";
    std::string ways;
    hanging.forEach([&](int h) {
      (b_.blockers(d, h) & others).forEach([&](int j) {
        ways += (ways.empty() ? "" : ", ") + wayOutLine(p_.parts[static_cast<std::size_t>(h)].name,
                                                      p_.parts[static_cast<std::size_t>(j)].name,
                                                      a_.directions().vectors[static_cast<std::size_t>(d)]);
      });
    });
    return ", and taken along they are blocked by " + p_.partSetName(by) +
           " (if they leave it by a way the straight test cannot see, add " + ways +
           " to the product's \"leaves\" in product.json)";
  }

  // Directions as a user reads them: all, all but a few, a few, or how many
  // with the first of them.
  std::string directionsText(const std::vector<int>& dirs) const {
    const auto& names = a_.directions().names;
    const int m = b_.directionCount(), n = static_cast<int>(dirs.size());
    auto list = [&](const std::vector<int>& ds, std::size_t most) {
      std::string t;
      for (std::size_t k = 0; k < ds.size() && k < most; ++k) t += (k ? ", " : "") + names[static_cast<std::size_t>(ds[k])];
      return t;
    };
    if (n == m) return "every direction";
    if (m - n <= 3) {
      std::vector<int> others;
      for (int d = 0; d < m; ++d)
        if (!std::binary_search(dirs.begin(), dirs.end(), d)) others.push_back(d);
      return "every direction but " + list(others, 3);
    }
    if (n <= 4) return list(dirs, 4);
    return std::to_string(n) + " of the " + std::to_string(m) + " directions (" + list(dirs, 4) + ", ...)";
  }

  // `from` and every part of s that blocks it along d, transitively: the
  // smallest set holding `from` that can leave s along d. A set that stays
  // whole inside s and meets the move goes all along.
  PartSet closure(const PartSet& from, const PartSet& s, int d) const {
    PartSet c = from, frontier = c;
    while (frontier.any()) {
      PartSet next;
      frontier.forEach([&](int i) { next |= b_.blockers(d, i); });
      next = (next & s).minus(c);
      c |= next;
      frontier = next;
      if (frontier.none())
        for (const PartSet& w : whole_)
          if (w.subsetOf(s) && !(w == s) && w.intersects(c) && !w.subsetOf(c)) frontier |= w.minus(c), c |= w;
    }
    return c;
  }

  bool separable(const PartSet& c, const PartSet& rest) const {
    if (!connectedSet(adj_, c) || !connectedSet(adj_, rest)) return false;
    for (const auto& u : p_.unstable)
      if (u == c || u == rest) return false;
    const Stability& st = a_.stability();
    if (st.active() && (!st.stable(c) || !st.stable(rest))) return false;
    return a_.feasibility().check(c, rest) != kInfeasible;
  }

  // The parts of s outside its largest connected piece.
  PartSet outsideLargestPiece(const PartSet& s) const {
    PartSet left = s, largest;
    while (left.any()) {
      const PartSet piece = reachable(adj_, left, left.lowest());
      if (piece.count() > largest.count()) largest = piece;
      left = left.minus(piece);
    }
    return s.minus(largest);
  }

  const ProductAnalysis& a_;
  const Product& p_;
  const DirectionalBlocking& b_;
  std::vector<PartSet> adj_;
  const std::vector<PartSet>& whole_;
  std::unordered_set<PartSet, PartSetHash> apart_, stuck_;
  PartSet deadEnd_;
  long tried_ = 0;
};

}  // namespace

GreedyDisassembly greedyDisassembly(const ProductAnalysis& analysis, const std::vector<PartSet>& whole) {
  GreedyDisassembly r;
  const Product& p = analysis.product();
  if (!analysis.blocking()) {
    r.outcome = p.partCount() > 0 && connectedSet(p.adjacency(), p.allParts()) ? GreedyDisassembly::Apart
                                                                               : GreedyDisassembly::Stuck;
    if (r.outcome == GreedyDisassembly::Stuck) r.stuck = p.allParts();
    return r;
  }
  Greedy g(analysis, whole);
  const Greedy::Outcome o = g.apart(p.allParts());
  r.outcome = o == Greedy::Outcome::Apart   ? GreedyDisassembly::Apart
              : o == Greedy::Outcome::Stuck ? GreedyDisassembly::Stuck
                                            : GreedyDisassembly::Unknown;
  if (r.outcome != GreedyDisassembly::Apart && g.deadEnd().any()) {
    r.stuck = g.deadEnd();
    r.why = g.why(r.stuck);
  }
  return r;
}

}  // namespace asmplan
