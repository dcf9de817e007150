#include "core/counting/StorageComparison.hpp"

#include <vector>

namespace asmplan {

namespace {

// By[v][m]: how many trees (or sequences) below node v have m operations.
using ByOperations = std::vector<BigInt>;

// The trees below a hyperarc's children, combined: the counts multiply and
// the operations add (seq: the children's sequences also interleave, in
// C(a + b, a) ways for a and b operations).
ByOperations combine(const ByOperations& left, const ByOperations& right, bool interleave,
                     const std::vector<std::vector<BigInt>>& binom) {
  ByOperations out(left.size() + right.size() - 1);
  for (std::size_t a = 0; a < left.size(); ++a) {
    if (left[a].is_zero()) continue;
    for (std::size_t b = 0; b < right.size(); ++b)
      if (!right[b].is_zero()) {
        BigInt term = left[a] * right[b];
        if (interleave) term *= binom[a + b][a];
        out[a + b] += term;
      }
  }
  return out;
}

}  // namespace

StorageComparison storageComparison(const AndOrGraph& g) {
  StorageComparison s;
  const std::size_t n = g.nodeCount();
  s.hyperarcs = g.hyperarcCount();
  if (n == 0) return s;
  s.andOr.items = 1;
  s.andOr.nodes = n;
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h) s.andOr.arcs += g.arcChildren(h).size();

  const int parts = g.partCount();
  std::vector<std::vector<BigInt>> binom(parts + 1);
  for (int i = 0; i <= parts; ++i) {
    binom[i].resize(i + 1);
    binom[i][0] = binom[i][i] = 1;
    for (int k = 1; k < i; ++k) binom[i][k] = binom[i - 1][k - 1] + binom[i - 1][k];
  }
  std::vector<ByOperations> trees(n), sequences(n);
  for (std::size_t v = n; v-- > 0;) {
    if (g.nodeSize(v) == 1) {
      trees[v] = sequences[v] = {BigInt(1)};
      continue;
    }
    ByOperations t, q;
    for (std::uint32_t h = g.firstArc(v); h < g.lastArc(v); ++h) {
      ByOperations ct{BigInt(1)}, cq{BigInt(1)};
      bool dead = false;
      for (std::uint32_t c : g.arcChildren(h)) {
        if (trees[c].empty()) {
          dead = true;  // a child that cannot be taken apart
          break;
        }
        ct = combine(ct, trees[c], false, binom);
        cq = combine(cq, sequences[c], true, binom);
      }
      if (dead) continue;
      // The hyperarc itself is one more operation, the last one.
      if (t.size() < ct.size() + 1) t.resize(ct.size() + 1);
      if (q.size() < cq.size() + 1) q.resize(cq.size() + 1);
      for (std::size_t m = 0; m < ct.size(); ++m) t[m + 1] += ct[m];
      for (std::size_t m = 0; m < cq.size(); ++m) q[m + 1] += cq[m];
    }
    trees[v] = std::move(t);
    sequences[v] = std::move(q);
  }
  for (std::size_t m = 0; m < trees[0].size(); ++m) {
    s.precedence.items += trees[0][m];
    s.precedence.nodes += trees[0][m] * m;
    // A diagram of m operations has m - 1 arcs (one for a single part: none).
    if (m > 0) s.precedence.arcs += trees[0][m] * (m - 1);
  }
  for (std::size_t m = 0; m < sequences[0].size(); ++m) {
    s.fixed.items += sequences[0][m];
    s.fixed.nodes += sequences[0][m] * m;
    if (m > 0) s.fixed.arcs += sequences[0][m] * (m - 1);
  }
  return s;
}

}  // namespace asmplan
