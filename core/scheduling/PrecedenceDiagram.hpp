// A precedence diagram: a partial order over some of the product's liaisons
// (concepts §6). Text form: "cap-receptacle < receptacle-handle;
// stick-receptacle < receptacle-handle", where each statement is a chain
// "l1 < l2 < ..." (or one liaison alone) and a liaison is "partA-partB".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/scheduling/MateRule.hpp"
#include "core/search/Plan.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

struct PrecedenceDiagram {
  std::vector<int> liaisons;                 // product liaison indices, in first-mention order
  std::vector<std::vector<int>> before;      // before[i]: diagram indices that precede liaisons[i] directly
};

// Parses and validates: every liaison exists in the product, and the order
// has no cycle. Throws InputError(source, place, reason).
PrecedenceDiagram parsePrecedenceDiagram(const Product& p, const std::string& text, const std::string& source);

// The liaison order of an assembly plan's tree: each hyperarc is represented
// by the first liaison it establishes (product order), and a hyperarc's
// liaison follows those of the hyperarcs that made its children.
PrecedenceDiagram diagramOfTree(const AndOrGraph& g, const Product& p, const Plan& plan);

std::string precedenceDiagramText(const Product& p, const PrecedenceDiagram& d);

// A mate is allowed when exactly one diagram liaison it establishes is new
// and every liaison that precedes it (transitively) is established.
class PrecedenceRule final : public MateRule {
 public:
  PrecedenceRule(const AndOrGraph& g, const Product& p, PrecedenceDiagram d);
  const char* name() const override { return "precedence"; }
  bool allows(std::uint32_t h, std::span<const std::uint32_t> blocks, std::uint32_t progress) const override;
  const PrecedenceDiagram& diagram() const { return d_; }

 private:
  const AndOrGraph& g_;
  PrecedenceDiagram d_;
  std::vector<std::pair<int, int>> ends_;         // per diagram liaison: its two parts
  std::vector<std::vector<std::uint64_t>> preds_;  // transitive predecessors, as bitsets
};

}  // namespace asmplan
