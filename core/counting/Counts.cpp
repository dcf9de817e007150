#include "core/counting/Counts.hpp"

#include "core/counting/ModularCounts.hpp"

#include <unordered_map>

namespace asmplan {

namespace {

std::vector<std::vector<BigInt>> binomials(int n) {
  std::vector<std::vector<BigInt>> c(n + 1);
  for (int i = 0; i <= n; ++i) {
    c[i].resize(i + 1);
    c[i][0] = c[i][i] = 1;
    for (int k = 1; k < i; ++k) c[i][k] = c[i - 1][k - 1] + c[i - 1][k];
  }
  return c;
}

// Binary graphs: a subtree of node c always has |c|-1 operations, so the
// interleavings of two children's sequences are C(a+b, a).
BigInt sequencesBinary(const AndOrGraph& g) {
  const std::size_t n = g.nodeCount();
  const auto binom = binomials(g.partCount());
  std::vector<BigInt> s(n);
  BigInt term, tmp;
  for (std::size_t v = n; v-- > 0;) {
    if (g.nodeSize(v) == 1) {
      s[v] = 1;
      continue;
    }
    BigInt acc = 0;
    const int total = g.nodeSize(v) - 2;
    for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h) {
      const auto kids = g.arcChildren(h);
      const BigInt& a = s[kids[0]];
      const BigInt& b = s[kids[1]];
      if (a.is_zero() || b.is_zero()) continue;
      boost::multiprecision::multiply(tmp, a, b);
      boost::multiprecision::multiply(term, tmp, binom[total][g.nodeSize(kids[0]) - 1]);
      acc += term;
    }
    s[v] = std::move(acc);
  }
  return n ? s[0] : BigInt(0);
}

// Any arity: a k-connector is one operation, so a subtree's operation count
// varies; keep, per node, the number of sequences for each count.
BigInt sequencesGeneral(const AndOrGraph& g) {
  const std::size_t n = g.nodeCount();
  const auto binom = binomials(g.partCount());
  std::vector<std::vector<BigInt>> s(n);  // s[v][m]: sequences with m operations
  for (std::size_t v = n; v-- > 0;) {
    if (g.nodeSize(v) == 1) {
      s[v] = {BigInt(1)};
      continue;
    }
    std::vector<BigInt> acc;
    for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h) {
      std::vector<BigInt> comb{BigInt(1)};
      for (std::uint32_t c : g.arcChildren(h)) {
        const auto& sc = s[c];
        if (sc.empty()) {  // a child that cannot be taken apart
          comb.clear();
          break;
        }
        std::vector<BigInt> next(comb.size() + sc.size() - 1);
        for (std::size_t a = 0; a < comb.size(); ++a) {
          if (comb[a].is_zero()) continue;
          for (std::size_t b = 0; b < sc.size(); ++b)
            if (!sc[b].is_zero()) next[a + b] += comb[a] * sc[b] * binom[a + b][a];
        }
        comb = std::move(next);
      }
      if (comb.empty()) continue;
      if (acc.size() < comb.size() + 1) acc.resize(comb.size() + 1);
      for (std::size_t m = 0; m < comb.size(); ++m) acc[m + 1] += comb[m];
    }
    s[v] = std::move(acc);
  }
  BigInt total = 0;
  if (n)
    for (const auto& x : s[0]) total += x;
  return total;
}

// The states (partitions of the parts into node blocks), with part sets of
// W words: one word for products of up to 64 parts, the common case, where
// the memo and the subset tests are several times faster.
template <int W>
class StateCounter {
 public:
  using Set = BasicPartSet<W>;
  explicit StateCounter(const AndOrGraph& g) : parts_(g.partCount()) {
    byLowest_.resize(parts_);
    for (std::size_t v = 0; v < g.nodeCount(); ++v) {
      const Set b = widen<W>(g.nodeParts(v));
      byLowest_[b.lowest()].push_back(b);
    }
    if (parts_ <= 22) {
      direct_.assign(std::size_t{1} << parts_, false);
      for (std::size_t v = 0; v < g.nodeCount(); ++v) direct_[g.nodeParts(v).w[0]] = true;
    }
    memo_.reserve(g.nodeCount());
  }

  BigInt count() { return parts_ == 0 ? BigInt(0) : f(Set::firstN(parts_)); }

 private:
  // f(R): partitions of R into node blocks. The block holding R's lowest part
  // is chosen first, so each partition is counted once.
  const BigInt& f(const Set& r) {
    auto it = memo_.find(r);
    if (it != memo_.end()) return it->second;
    BigInt acc = 0;
    if (r.none()) {
      acc = 1;
    } else {
      const int v = r.lowest();
      const int rest = r.count() - 1;
      const auto& candidates = byLowest_[v];
      if (!direct_.empty() && rest < 40 && (std::size_t{1} << rest) < candidates.size()) {
        // Few parts left: try every subset of R that holds v.
        const std::uint64_t others = r.w[0] & ~(std::uint64_t{1} << v);
        std::uint64_t t = 0;
        do {
          const std::uint64_t block = t | (std::uint64_t{1} << v);
          if (direct_[block]) {
            Set b;
            b.w[0] = block;
            acc += f(r.minus(b));
          }
          t = (t - others) & others;  // next subset of `others`
        } while (t != 0);
      } else {
        for (const Set& b : candidates)
          if (b.subsetOf(r)) acc += f(r.minus(b));
      }
    }
    return memo_.emplace(r, std::move(acc)).first->second;
  }

  int parts_;
  std::vector<std::vector<Set>> byLowest_;
  std::vector<bool> direct_;
  std::unordered_map<Set, BigInt, PartSetHash> memo_;
};

}  // namespace

BigInt countTreesBig(const AndOrGraph& g) {
  const std::size_t n = g.nodeCount();
  std::vector<BigInt> t(n);
  BigInt tmp;
  for (std::size_t v = n; v-- > 0;) {
    if (g.nodeSize(v) == 1) {
      t[v] = 1;
      continue;
    }
    BigInt acc = 0;
    for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h) {
      const auto kids = g.arcChildren(h);
      tmp = t[kids[0]];
      for (std::size_t k = 1; k < kids.size() && !tmp.is_zero(); ++k) tmp *= t[kids[k]];
      acc += tmp;
    }
    t[v] = std::move(acc);
  }
  return n ? t[0] : BigInt(0);
}

BigInt countSequencesBig(const AndOrGraph& g) {
  return g.maxArity() <= 2 ? sequencesBinary(g) : sequencesGeneral(g);
}

BigInt countTrees(const AndOrGraph& g) {
  if (auto m = countTreesAndSequencesModular(g, true, false)) return std::move(m->trees);
  return countTreesBig(g);
}

BigInt countSequences(const AndOrGraph& g) {
  if (auto m = countTreesAndSequencesModular(g, false, true)) return std::move(m->sequences);
  return countSequencesBig(g);
}

BigInt countStates(const AndOrGraph& g) {
  if (g.nodeCount() == 0) return 0;
  if (g.partCount() <= 64) return StateCounter<1>(g).count();
  return StateCounter<kMaxParts / 64>(g).count();
}

GraphCounts countAll(const AndOrGraph& g, unsigned threads) {
  GraphCounts c;
  c.nodes = g.nodeCount();
  c.hyperarcs = g.hyperarcCount();
  if (auto m = countTreesAndSequencesModular(g, true, true, threads)) {
    c.trees = std::move(m->trees);
    c.sequences = std::move(m->sequences);
  } else {
    c.trees = countTreesBig(g);
    c.sequences = countSequencesBig(g);
  }
  c.states = countStates(g);
  return c;
}

}  // namespace asmplan
