#include "tests/support/BruteForce.hpp"

#include <algorithm>
#include <deque>
#include <functional>

namespace asmplan::test {

namespace {

bool connected(const Product& p, Mask s) {
  if (!s) return false;
  Mask reached = s & (~s + 1);
  bool grew = true;
  while (grew) {
    grew = false;
    for (const auto& l : p.liaisons) {
      const Mask a = Mask{1} << l.a, b = Mask{1} << l.b;
      if (!(s & a) || !(s & b)) continue;
      if ((reached & a) && !(reached & b)) reached |= b, grew = true;
      if ((reached & b) && !(reached & a)) reached |= a, grew = true;
    }
  }
  return reached == s;
}

bool csp(const Product& p, Mask s) {
  if (!connected(p, s)) return false;
  for (const auto& u : p.unstable)
    if (u.w[0] == s) return false;
  return true;
}

int weightOf(const Product& p, const std::vector<Mask>& blocks) {
  int best = -1;
  for (const auto& l : p.liaisons) {
    const Mask a = Mask{1} << l.a, b = Mask{1} << l.b;
    for (std::size_t i = 0; i < blocks.size(); ++i)
      for (std::size_t j = 0; j < blocks.size(); ++j)
        if (i != j && (blocks[i] & a) && (blocks[j] & b)) best = std::max(best, p.operations[l.operation].complexity);
  }
  return std::max(best, 0);  // synthetic and test products are rigid: no DOF term
}

// All partitions of s into blocks (restricted growth strings over s's parts).
void setPartitions(Mask s, std::vector<Mask>& blocks, const std::function<void(const std::vector<Mask>&)>& f) {
  if (!s) {
    f(blocks);
    return;
  }
  const Mask low = s & (~s + 1);
  const Mask rest = s & ~low;
  // The block holding `low`: low plus any subset of rest.
  for (Mask t = rest;; t = (t - 1) & rest) {
    blocks.push_back(low | t);
    setPartitions(rest & ~t, blocks, f);
    blocks.pop_back();
    if (t == 0) break;
  }
}

}  // namespace

BruteGraph bruteGraph(const Product& p, const std::function<bool(Mask, Mask)>& feasible, int maxArity) {
  BruteGraph g;
  const Mask root = (Mask{1} << p.partCount()) - 1;
  if (!csp(p, root)) return g;
  std::deque<Mask> todo{root};
  g.nodes.insert(root);
  while (!todo.empty()) {
    const Mask s = todo.front();
    todo.pop_front();
    std::vector<Mask> blocks;
    setPartitions(s, blocks, [&](const std::vector<Mask>& bs) {
      const int k = static_cast<int>(bs.size());
      if (k < 2 || k > maxArity) return;
      for (Mask b : bs)
        if (!csp(p, b)) return;
      int stuck = 0;
      for (Mask b : bs) stuck += !feasible(b, s & ~b);
      if (k == 2 ? stuck == 2 : stuck > 1) return;
      BruteArc a{s, bs, weightOf(p, bs)};
      std::sort(a.children.begin(), a.children.end());
      g.arcs.push_back(a);
      for (Mask b : bs)
        if (g.nodes.insert(b).second) todo.push_back(b);
    });
  }
  std::sort(g.arcs.begin(), g.arcs.end());
  return g;
}

namespace {

// Every tree below `node`, each as the list of its arcs (indices into g.arcs).
std::vector<std::vector<std::size_t>> treesBelow(const BruteGraph& g, Mask node) {
  if ((node & (node - 1)) == 0) return {{}};
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t h = 0; h < g.arcs.size(); ++h) {
    if (g.arcs[h].parent != node) continue;
    std::vector<std::vector<std::size_t>> partial{{h}};
    for (Mask c : g.arcs[h].children) {
      const auto sub = treesBelow(g, c);
      std::vector<std::vector<std::size_t>> next;
      for (const auto& a : partial)
        for (const auto& b : sub) {
          auto t = a;
          t.insert(t.end(), b.begin(), b.end());
          next.push_back(t);
        }
      partial = std::move(next);
    }
    out.insert(out.end(), partial.begin(), partial.end());
  }
  return out;
}

// Orders of a tree's operations in which every child is built before its parent.
std::uint64_t linearExtensions(const BruteGraph& g, const std::vector<std::size_t>& tree) {
  std::vector<bool> done(tree.size(), false);
  std::set<Mask> built;
  std::function<std::uint64_t(std::size_t)> go = [&](std::size_t left) -> std::uint64_t {
    if (left == 0) return 1;
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < tree.size(); ++i) {
      if (done[i]) continue;
      bool ready = true;
      for (Mask c : g.arcs[tree[i]].children) ready = ready && ((c & (c - 1)) == 0 || built.count(c));
      if (!ready) continue;
      done[i] = true;
      built.insert(g.arcs[tree[i]].parent);
      total += go(left - 1);
      built.erase(g.arcs[tree[i]].parent);
      done[i] = false;
    }
    return total;
  };
  return go(tree.size());
}

}  // namespace

BigInt bruteTrees(const BruteGraph& g, Mask root) {
  if (!g.nodes.count(root)) return 0;
  return BigInt(treesBelow(g, root).size());
}

BigInt bruteSequences(const BruteGraph& g, Mask root) {
  if (!g.nodes.count(root)) return 0;
  BigInt total = 0;
  for (const auto& t : treesBelow(g, root)) total += linearExtensions(g, t);
  return total;
}

BigInt bruteStates(const BruteGraph& g, int parts) {
  if (g.nodes.empty()) return 0;
  BigInt total = 0;
  std::vector<Mask> blocks;
  setPartitions((Mask{1} << parts) - 1, blocks, [&](const std::vector<Mask>& bs) {
    for (Mask b : bs)
      if (!g.nodes.count(b)) return;
    ++total;
  });
  return total;
}

}  // namespace asmplan::test
