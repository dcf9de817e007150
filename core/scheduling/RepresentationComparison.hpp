// The comparison of concepts §6: a workstation scheduled with each of the
// three plan representations (the fixed sequence, the precedence diagram,
// the AND/OR graph) for the same arrival orders. Each representation has
// its exact search, its online policy and, when no arrival order can be
// completed with it, the reason, found once up front so that no order is
// searched in vain. `schedule`, the viewer and the report all compare
// through here.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/scheduling/FixedSequence.hpp"
#include "core/graph/JoinIndex.hpp"
#include "core/scheduling/MateCompletion.hpp"
#include "core/scheduling/PrecedenceDiagram.hpp"
#include "core/model/Product.hpp"
#include "core/scheduling/Workstation.hpp"

namespace asmplan {

class RepresentationComparison {
 public:
  enum Kind { Fixed, Precedence, AndOr };
  static constexpr int kCount = 3;
  static const char* key(int r);    // "fixed", "precedence", "andor"
  static const char* title(int r);  // "fixed sequence", "precedence diagram", "AND/OR graph"

  // The graph, the product and the index must outlive the comparison.
  // Throws WorkstationLimit when the check that some order can be completed
  // needs more than maxStates configurations.
  RepresentationComparison(const AndOrGraph& g, const Product& p, const JoinIndex& joins, FixedSequence sequence,
                           PrecedenceDiagram diagram, int arms, std::size_t maxStates);
  ~RepresentationComparison();

  const FixedSequence& sequence() const { return sequence_; }
  const PrecedenceDiagram& diagram() const { return diagram_; }
  int arms() const { return arms_; }
  // Why no arrival order can be completed with the representation; empty
  // when every one can.
  const std::string& obstacle(int r) const { return reps_[static_cast<std::size_t>(r)].obstacle; }

  // The least actions for the order (nullopt: the representation cannot
  // complete it), with one schedule reaching it in `trace`. Throws
  // WorkstationLimit when one order needs more than maxStates states.
  std::optional<int> leastActions(int r, std::span<const int> order, std::vector<WorkstationAction>* trace = nullptr);
  // The same for the online policy (no look-ahead).
  std::optional<int> onlineActions(int r, std::span<const int> order, std::vector<WorkstationAction>* trace = nullptr);

 private:
  struct Representation {
    std::unique_ptr<MateRule> rule;
    std::unique_ptr<MateCompletion> completion;
    std::unique_ptr<Workstation> exact;
    std::string obstacle;
  };
  const JoinIndex& joins_;
  FixedSequence sequence_;
  PrecedenceDiagram diagram_;
  int arms_;
  std::array<Representation, kCount> reps_;
};

}  // namespace asmplan
