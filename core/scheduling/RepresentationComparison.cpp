#include "core/scheduling/RepresentationComparison.hpp"

#include "core/scheduling/OnlinePolicy.hpp"

namespace asmplan {

namespace {

std::string blocksText(const AndOrGraph& g, const std::vector<std::uint32_t>& blocks) {
  std::string s;
  for (std::uint32_t b : blocks) s += (s.empty() ? "" : ", ") + g.nodeName(b);
  return s;
}

}  // namespace

const char* RepresentationComparison::key(int r) {
  static const char* keys[kCount] = {"fixed", "precedence", "andor"};
  return keys[r];
}

const char* RepresentationComparison::title(int r) {
  static const char* titles[kCount] = {"fixed sequence", "precedence diagram", "AND/OR graph"};
  return titles[r];
}

RepresentationComparison::RepresentationComparison(const AndOrGraph& g, const Product& p, const JoinIndex& joins,
                                                   FixedSequence sequence, PrecedenceDiagram diagram, int arms,
                                                   std::size_t maxStates)
    : joins_(joins), sequence_(std::move(sequence)), diagram_(std::move(diagram)), arms_(arms) {
  reps_[Fixed].rule = std::make_unique<FixedSequenceRule>(sequence_);
  reps_[Precedence].rule = std::make_unique<PrecedenceRule>(g, p, diagram_);
  reps_[AndOr].rule = std::make_unique<AndOrRule>();
  std::vector<std::uint32_t> singles;
  for (int i = 0; i < g.partCount(); ++i) singles.push_back(static_cast<std::uint32_t>(g.findNode(PartSet::single(i))));
  for (int r = 0; r < kCount; ++r) {
    Representation& rep = reps_[static_cast<std::size_t>(r)];
    rep.completion = std::make_unique<MateCompletion>(joins, *rep.rule, arms, maxStates);
    rep.exact = std::make_unique<Workstation>(joins, *rep.rule, arms, maxStates);
    // A mate of more subassemblies than there are manipulators ends the
    // sequence at once; otherwise, whether the single parts can be joined
    // into the product at all, in any order.
    if (r == Fixed)
      for (std::size_t k = 0; k < sequence_.hyperarcs.size() && rep.obstacle.empty(); ++k)
        if (const auto kids = g.arcChildren(sequence_.hyperarcs[k]); static_cast<int>(kids.size()) > arms)
          rep.obstacle = "mate " + std::to_string(k + 1) + " of the sequence joins " + std::to_string(kids.size()) +
                         " subassemblies at once; the workstation has " + std::to_string(arms) + " manipulators";
    if (!rep.obstacle.empty() || rep.completion->completable(singles, 0)) continue;
    rep.obstacle = r == AndOr ? "no assembly plan uses only mates of at most " + std::to_string(arms) +
                                    " subassemblies (one per manipulator)"
                              : "the diagram allows no mate that finishes the product: its mates stop at " +
                                    blocksText(g, rep.completion->deadEnd());
  }
}

RepresentationComparison::~RepresentationComparison() = default;

std::optional<int> RepresentationComparison::leastActions(int r, std::span<const int> order,
                                                          std::vector<WorkstationAction>* trace) {
  Representation& rep = reps_[static_cast<std::size_t>(r)];
  if (!rep.obstacle.empty()) return std::nullopt;
  return rep.exact->leastActions(order, trace);
}

std::optional<int> RepresentationComparison::onlineActions(int r, std::span<const int> order,
                                                           std::vector<WorkstationAction>* trace) {
  Representation& rep = reps_[static_cast<std::size_t>(r)];
  if (!rep.obstacle.empty()) return std::nullopt;
  return asmplan::onlineActions(joins_, *rep.rule, *rep.completion, arms_, order, trace);
}

}  // namespace asmplan
