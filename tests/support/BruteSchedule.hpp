// The workstation of concepts §6 searched plainly, for the tests: the rule
// of each plan representation written again from concepts §6, on part
// masks, and a breadth-first search over every acquire, buffer, retrieve
// and mate (small products only).
#pragma once

#include <optional>
#include <tuple>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/scheduling/FixedSequence.hpp"
#include "core/scheduling/PrecedenceDiagram.hpp"
#include "core/model/Product.hpp"
#include "tests/support/BruteForce.hpp"

namespace asmplan::test {

Mask maskOf(const PartSet& s);

struct BruteRule {
  enum Kind { Fixed, Precedence, AndOr } kind = AndOr;
  std::vector<std::vector<Mask>> sequence;   // fixed: each mate's children, ascending
  std::vector<std::pair<int, int>> diagram;  // precedence: liaison ends
  std::vector<std::vector<bool>> precedes;   // precedes[i][j]: i before j (transitively)
};

struct BruteState {
  int next = 0, mates = 0;
  std::vector<Mask> held, buffered;  // ascending
  auto tie() const { return std::tie(next, mates, held, buffered); }
  bool operator<(const BruteState& o) const { return tie() < o.tie(); }
};

// Whether the rule allows joining `kids` (masks) in state s.
bool bruteAllows(const AndOrGraph& g, const BruteRule& r, const BruteState& s, const std::vector<Mask>& kids);
// The least actions for the arrival order, breadth-first; nullopt: none completes.
std::optional<int> bruteLeast(const AndOrGraph& g, const BruteRule& r, int arms, const std::vector<int>& order);
BruteRule bruteFixed(const AndOrGraph& g, const FixedSequence& s);
BruteRule brutePrecedence(const Product& p, const PrecedenceDiagram& d);

}  // namespace asmplan::test
