// The computations behind the paper's tables (app/PaperReport): Table I's
// family sizes, Table II's weight terms and Table V's storage, each against
// an independent computation written plainly here and against the closed
// forms and figures of docs/concepts.md.
#include <algorithm>
#include <functional>
#include <set>

#include <gtest/gtest.h>

#include "core/counting/FamilySizes.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/counting/StorageComparison.hpp"
#include "core/model/Synthetic.hpp"
#include "core/search/WeightTerms.hpp"
#include "tests/support/SimpleProduct.hpp"

namespace asmplan {
namespace {

using Adjacency = std::vector<std::uint32_t>;  // per part, the mask of its neighbours

Adjacency completeGraph(int n) {
  Adjacency a(n);
  for (int i = 0; i < n; ++i) a[i] = ((1u << n) - 1) & ~(1u << i);
  return a;
}

Adjacency chainGraph(int n) {
  Adjacency a(n, 0);
  for (int i = 0; i + 1 < n; ++i) a[i] |= 1u << (i + 1), a[i + 1] |= 1u << i;
  return a;
}

bool connected(const Adjacency& a, std::uint32_t s) {
  if (s == 0) return false;
  std::uint32_t reached = s & (~s + 1), frontier = reached;
  while (frontier) {
    std::uint32_t next = 0;
    for (int i = 0; i < 32; ++i)
      if (frontier >> i & 1) next |= a[i] & s;
    frontier = next & ~reached;
    reached |= next;
  }
  return reached == s;
}

// Connected subsets, and partitions of all parts into connected blocks (the
// block of the lowest remaining part chosen first), over plain masks.
struct PlainCounts {
  BigInt nodes, states;
};
PlainCounts plainCounts(const Adjacency& a) {
  const int n = static_cast<int>(a.size());
  const std::uint32_t all = (1u << n) - 1;
  std::vector<char> ok(all + 1, 0);
  PlainCounts c;
  for (std::uint32_t s = 1; s <= all; ++s)
    if ((ok[s] = connected(a, s))) c.nodes += 1;
  std::vector<BigInt> f(all + 1);
  f[0] = 1;
  for (std::uint32_t r = 1; r <= all; ++r) {
    const std::uint32_t low = r & (~r + 1), rest = r & ~low;
    for (std::uint32_t t = rest;; t = (t - 1) & rest) {
      if (ok[t | low]) f[r] += f[r & ~(t | low)];
      if (t == 0) break;
    }
  }
  c.states = f[all];
  return c;
}

// Set partitions listed one by one (restricted growth strings), for small n.
long long listedPartitions(int n, const Adjacency& a) {
  std::vector<int> block(n, 0);
  long long count = 0;
  std::function<void(int, int)> go = [&](int i, int blocks) {
    if (i == n) {
      for (int b = 0; b < blocks; ++b) {
        std::uint32_t m = 0;
        for (int k = 0; k < n; ++k)
          if (block[k] == b) m |= 1u << k;
        if (!connected(a, m)) return;
      }
      ++count;
      return;
    }
    for (int b = 0; b <= blocks; ++b) {
      block[i] = b;
      go(i + 1, std::max(blocks, b + 1));
    }
  };
  go(0, 0);
  return count;
}

TEST(PaperTables, TableOneMatchesPlainCountsAndClosedForms) {
  const auto rows = familySizeTable(15);
  ASSERT_EQ(rows.size(), 15u);
  for (const auto& r : rows) {
    SCOPED_TRACE("N = " + std::to_string(r.parts));
    const PlainCounts strong = plainCounts(completeGraph(r.parts)), weak = plainCounts(chainGraph(r.parts));
    EXPECT_EQ(r.strongNodes, strong.nodes);
    EXPECT_EQ(r.strongStates, strong.states);
    EXPECT_EQ(r.weakNodes, weak.nodes);
    EXPECT_EQ(r.weakStates, weak.states);
    EXPECT_EQ(r.strongNodes, r.strongNodesClosed);
    EXPECT_EQ(r.strongStates, r.strongStatesClosed);
    EXPECT_EQ(r.weakNodes, r.weakNodesClosed);
    EXPECT_EQ(r.weakStates, r.weakStatesClosed);
    if (r.parts <= 9) {
      EXPECT_EQ(r.strongStates, listedPartitions(r.parts, completeGraph(r.parts)));
      EXPECT_EQ(r.weakStates, listedPartitions(r.parts, chainGraph(r.parts)));
    }
  }
  // The figures of concepts §2.
  EXPECT_EQ(rows[8].strongStates, 21147);
  EXPECT_EQ(rows[14].strongStates, 1382958545);
  EXPECT_EQ(rows[14].strongNodes, 32767);
  EXPECT_EQ(rows[14].weakNodes, 120);
  EXPECT_EQ(rows[14].weakStates, 16384);
  EXPECT_EQ(bellNumber(0), 1);
  EXPECT_EQ(bellNumber(5), 52);
}

// Every tree below `root`, listed: each as its hyperarcs.
std::vector<std::vector<std::uint32_t>> listTrees(const AndOrGraph& g, std::uint32_t root) {
  if (g.nodeSize(root) == 1) return {{}};
  std::vector<std::vector<std::uint32_t>> out;
  for (std::uint32_t h = g.firstArc(root); h < g.lastArc(root); ++h) {
    std::vector<std::vector<std::uint32_t>> partial{{h}};
    for (std::uint32_t c : g.arcChildren(h)) {
      std::vector<std::vector<std::uint32_t>> next;
      for (const auto& t : partial)
        for (const auto& sub : listTrees(g, c)) {
          auto u = t;
          u.insert(u.end(), sub.begin(), sub.end());
          next.push_back(u);
        }
      partial = std::move(next);
    }
    out.insert(out.end(), partial.begin(), partial.end());
  }
  return out;
}

// The orders of a tree's hyperarcs in which every child is made before its
// parent is joined, by trying every permutation.
long long listedOrders(const AndOrGraph& g, std::vector<std::uint32_t> tree) {
  std::sort(tree.begin(), tree.end());
  long long count = 0;
  do {
    std::set<std::uint32_t> made;
    for (int i = 0; i < g.partCount(); ++i) made.insert(static_cast<std::uint32_t>(g.findNode(PartSet::single(i))));
    bool ok = true;
    for (std::uint32_t h : tree) {
      for (std::uint32_t c : g.arcChildren(h)) ok = ok && made.count(c);
      made.insert(g.arcParent(h));
    }
    count += ok;
  } while (std::next_permutation(tree.begin(), tree.end()));
  return count;
}

void expectStorageAsListed(const AndOrGraph& g) {
  const StorageComparison s = storageComparison(g);
  BigInt arcs = 0;
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h) arcs += g.arcChildren(h).size();
  EXPECT_EQ(s.andOr.nodes, g.nodeCount());
  EXPECT_EQ(s.hyperarcs, g.hyperarcCount());
  EXPECT_EQ(s.andOr.arcs, arcs);
  BigInt trees = 0, treeNodes = 0, treeArcs = 0, seqs = 0, seqNodes = 0, seqArcs = 0;
  for (const auto& t : listTrees(g, 0)) {
    const long long ops = static_cast<long long>(t.size()), orders = listedOrders(g, t);
    trees += 1;
    treeNodes += ops;
    treeArcs += ops - 1;
    seqs += orders;
    seqNodes += orders * ops;
    seqArcs += orders * (ops - 1);
  }
  EXPECT_EQ(s.precedence.items, trees);
  EXPECT_EQ(s.precedence.nodes, treeNodes);
  EXPECT_EQ(s.precedence.arcs, treeArcs);
  EXPECT_EQ(s.fixed.items, seqs);
  EXPECT_EQ(s.fixed.nodes, seqNodes);
  EXPECT_EQ(s.fixed.arcs, seqArcs);
  EXPECT_EQ(s.precedence.items, countTrees(g));
  EXPECT_EQ(s.fixed.items, countSequences(g));
}

TEST(PaperTables, StorageMatchesTheListedTreesAndSequences) {
  const AndOrGraph& g = test::simpleGraph();
  expectStorageAsListed(g);
  // The simple product: 8 trees of 3 operations, 10 sequences.
  const StorageComparison s = storageComparison(g);
  EXPECT_EQ(s.andOr.nodes, 12);
  EXPECT_EQ(s.andOr.arcs, 30);
  EXPECT_EQ(s.precedence.items, 8);
  EXPECT_EQ(s.precedence.nodes, 24);
  EXPECT_EQ(s.precedence.arcs, 16);
  EXPECT_EQ(s.fixed.items, 10);
  EXPECT_EQ(s.fixed.nodes, 30);
  EXPECT_EQ(s.fixed.arcs, 20);
  // Binary and k-connector graphs of synthetic products.
  for (const char* spec : {"complete:5", "chain:6", "star:5", "random:6:2.4:3"}) {
    SCOPED_TRACE(spec);
    expectStorageAsListed(ProductAnalysis(syntheticProduct(spec)).buildGraph().graph);
    BuildOptions k3;
    k3.maxArity = 3;
    expectStorageAsListed(ProductAnalysis(syntheticProduct(spec)).buildGraph(k3).graph);
  }
}

TEST(PaperTables, WeightTermsOfTheSimpleProductAreThoseOfTheReference) {
  const AndOrGraph& g = test::simpleGraph();
  const Product& p = test::simpleAnalysis().product();
  ASSERT_EQ(g.hyperarcCount(), 15u);
  for (std::size_t h = 0; h < g.hyperarcCount(); ++h) {
    SCOPED_TRACE("h" + std::to_string(h));
    const WeightTerms w = weightTerms(g, p, h);
    // The complexity: the largest among the liaisons between different children.
    const auto kids = g.arcChildren(h);
    int largest = 0;
    std::string name;
    for (const auto& l : p.liaisons) {
      int ca = -1, cb = -1;
      for (std::size_t k = 0; k < kids.size(); ++k) {
        if (g.nodeParts(kids[k]).test(l.a)) ca = static_cast<int>(k);
        if (g.nodeParts(kids[k]).test(l.b)) cb = static_cast<int>(k);
      }
      if (ca >= 0 && cb >= 0 && ca != cb && p.operations[l.operation].complexity > largest)
        largest = p.operations[l.operation].complexity, name = p.operations[l.operation].name;
    }
    EXPECT_EQ(w.complexity, largest);
    EXPECT_EQ(w.operation, name);
    EXPECT_EQ(w.sum(), g.arcWeight(h));
    // The weights of concepts §7, by what the join does.
    std::set<std::string> children;
    for (std::uint32_t c : kids) children.insert(g.nodeName(c));
    const std::string parent = g.nodeName(g.arcParent(h));
    int expected = -1;
    if (children.count("stick") && g.nodeSize(g.arcParent(h)) <= 3 && !children.count("cap") && !children.count("handle"))
      expected = 2;  // the stick into the bare or one-ended tube
    else if (children == std::set<std::string>{"cap", "stick"} || children == std::set<std::string>{"stick", "handle"})
      expected = 1;  // seating the stick in the cap or the handle
    else if (children == std::set<std::string>{"cap", "receptacle"} ||
             children == std::set<std::string>{"receptacle", "handle"})
      expected = 4;  // cap or handle onto the bare tube
    else if (children.count("stick+receptacle"))
      expected = 6;  // cap or handle onto the tube with the stick in it
    else if (g.nodeSize(g.arcParent(h)) == 3)
      expected = 7;  // cap+stick or stick+handle with the bare tube
    else if (children.count("cap") || children.count("handle"))
      expected = 5;  // closing the second end
    else
      expected = 7;  // the root split into two halves
    EXPECT_EQ(g.arcWeight(h), expected) << parent;
  }
}

}  // namespace
}  // namespace asmplan
