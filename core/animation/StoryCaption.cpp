#include "core/animation/StoryCaption.hpp"

namespace asmplan {

namespace {

bool isPlanStep(const StoryStep& st) { return st.kind == StoryStep::Join || st.kind == StoryStep::Split; }

// The block whose fall starts a recovery.
std::string fallenName(const Storyboard& sb, const Product& p) {
  const PartSet& f = sb.fallen;
  return f.none() || f == p.allParts() ? "the product" : p.partSetName(f);
}

}  // namespace

std::vector<long long> storyWeights(const Storyboard& sb, const AndOrGraph& g, const ArcCosts& disassembly) {
  std::vector<long long> weights;
  weights.reserve(sb.steps.size());
  for (const auto& st : sb.steps)
    weights.push_back(st.kind == StoryStep::Join    ? g.arcWeight(st.hyperarc)
                      : st.kind == StoryStep::Split ? static_cast<long long>(disassembly[st.hyperarc])
                                                    : 0);
  return weights;
}

std::string storyCaption(const Storyboard& sb, const AndOrGraph& g, const Product& p,
                         const std::vector<long long>& weights, double t) {
  const int k = sb.stepAt(t);
  if (k < 0) {
    if (sb.steps.empty()) return "at rest";
    if (t < sb.steps.front().start) return "ready";
    // Between two steps: say how far the plan got, "done" only at the end.
    int finished = 0, total = 0;
    for (const auto& st : sb.steps) {
      if (!isPlanStep(st)) continue;
      ++total;
      if (st.end <= t) ++finished;
    }
    if (finished >= total) return "done";
    if (finished == 0) return "execution error: " + fallenName(sb, p) + " fell apart";
    return "step " + std::to_string(finished) + " of " + std::to_string(total) + " done";
  }
  const StoryStep& st = sb.steps[static_cast<std::size_t>(k)];
  int index = 0, total = 0;
  for (std::size_t j = 0; j < sb.steps.size(); ++j) {
    if (!isPlanStep(sb.steps[j])) continue;
    ++total;
    if (static_cast<int>(j) <= k) ++index;
  }
  if (st.kind == StoryStep::FallApart) return "execution error: " + fallenName(sb, p) + " falls apart";
  if (st.kind == StoryStep::Lift) return "released: " + p.partSetName(st.moving) + " is taken out";
  const std::string op = g.operationNames[static_cast<std::size_t>(g.arcOperation(st.hyperarc))];
  const PartSet fixed = g.nodeParts(g.arcParent(st.hyperarc)).minus(st.moving);
  const std::string verb = st.kind == StoryStep::Join
                               ? op + " " + p.partSetName(st.moving) + " into " + p.partSetName(fixed)
                               : "undo " + op + ": take " + p.partSetName(st.moving) + " off " + p.partSetName(fixed);
  return "step " + std::to_string(index) + " of " + std::to_string(total) + ": " + verb + "  (weight " +
         std::to_string(weights[static_cast<std::size_t>(k)]) + ")";
}

long long costSoFar(const Storyboard& sb, const std::vector<long long>& weights, double t) {
  long long cost = 0;
  for (std::size_t k = 0; k < sb.steps.size(); ++k)
    if (sb.steps[k].end <= t) cost += weights[k];
  return cost;
}

}  // namespace asmplan
