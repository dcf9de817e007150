#include "core/scheduling/FixedSequence.hpp"

#include <algorithm>

#include "core/support/InputError.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/support/Remedy.hpp"

namespace asmplan {

namespace {

std::string blockList(const Product& p, const std::vector<PartSet>& blocks) {
  std::string s;
  for (const auto& b : blocks) s += (s.empty() ? "" : ", ") + p.partSetName(b);
  return s;
}

}  // namespace

FixedSequence parseFixedSequence(const Product& p, const JoinIndex& joins, const std::string& text,
                                 const std::string& source) {
  const AndOrGraph& g = joins.graph();
  std::vector<std::string> mates = splitTrimmed(text, ';');
  if (mates.size() > 1 && mates.back().empty()) mates.pop_back();  // a trailing ';'
  std::vector<PartSet> blocks;
  for (int i = 0; i < p.partCount(); ++i) blocks.push_back(PartSet::single(i));
  FixedSequence seq;
  for (std::size_t k = 0; k < mates.size(); ++k) {
    const std::string place = "mate " + std::to_string(k + 1) + " \"" + mates[k] + "\"";
    if (mates[k].empty()) throw InputError(source, place, "empty mate (mates are separated by ';')");
    const auto sides = splitTrimmed(mates[k], '|');
    if (sides.size() < 2)
      throw InputError(source, place, "a mate is written as the subassemblies it joins, A|B");
    std::vector<std::uint32_t> children;
    PartSet all;
    for (const auto& side : sides) {
      const PartSet s = parsePartSet(p, side, source, place);
      if (s.intersects(all))
        throw InputError(source, place, p.partSetName(s & all) + " is on two sides of the mate");
      all |= s;
      if (std::find(blocks.begin(), blocks.end(), s) == blocks.end())
        throw InputError(source, place,
                         p.partSetName(s) + " is not a subassembly at this point of the sequence (there are: " +
                             blockList(p, blocks) + ")");
      children.push_back(static_cast<std::uint32_t>(g.findNode(s)));
    }
    const long long h = joins.find(children);
    if (h < 0) {
      const std::string why = g.findNode(all) < 0
                                  ? p.partSetName(all) +
                                        " is not a node of the AND/OR graph (not connected, unstable, or never "
                                        "reached by feasible splits)"
                                  : "no feasible operation makes this join" + remedyClause(Remedy::ExplainSplit, " (", " shows why)");
      throw InputError(source, place, "not a hyperarc of the AND/OR graph: " + why);
    }
    for (std::uint32_t c : children) blocks.erase(std::find(blocks.begin(), blocks.end(), g.nodeParts(c)));
    blocks.push_back(all);
    seq.hyperarcs.push_back(static_cast<std::uint32_t>(h));
  }
  if (blocks.size() != 1)
    throw InputError(source, "\"" + text + "\"",
                     "the sequence ends with " + std::to_string(blocks.size()) + " subassemblies (" +
                         blockList(p, blocks) + "); it must assemble the whole product");
  return seq;
}

FixedSequence sequenceOfPlan(const Plan& plan) {
  FixedSequence s;
  for (const auto& st : plan.steps) s.hyperarcs.push_back(st.hyperarc);
  return s;
}

std::string fixedSequenceText(const AndOrGraph& g, const FixedSequence& s) {
  std::string out;
  for (std::uint32_t h : s.hyperarcs) {
    std::string mate;
    for (std::uint32_t c : g.arcChildren(h)) {
      mate += (mate.empty() ? "" : "|") + g.nodeName(c);
    }
    out += (out.empty() ? "" : "; ") + mate;
  }
  return out;
}

}  // namespace asmplan
