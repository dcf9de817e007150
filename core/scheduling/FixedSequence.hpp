// A fixed assembly sequence: its mates in order, each a hyperarc of the
// AND/OR graph. Text form: "cap|receptacle; cap+receptacle|stick; ..."
// (each mate as the subassemblies it joins, separated by '|').
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/graph/JoinIndex.hpp"
#include "core/scheduling/MateRule.hpp"
#include "core/search/Plan.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

struct FixedSequence {
  std::vector<std::uint32_t> hyperarcs;  // in execution order
};

// Parses and validates the text: every mate joins subassemblies that exist
// at that point, is a hyperarc of the graph, and the last one yields the
// whole product. Throws InputError(source, "mate K \"...\"", reason).
FixedSequence parseFixedSequence(const Product& p, const JoinIndex& joins, const std::string& text,
                                 const std::string& source);

// The sequence of a plan's steps (an assembly plan).
FixedSequence sequenceOfPlan(const Plan& plan);

std::string fixedSequenceText(const AndOrGraph& g, const FixedSequence& s);

// Allows only the next mate of the sequence.
class FixedSequenceRule final : public MateRule {
 public:
  explicit FixedSequenceRule(FixedSequence s) : s_(std::move(s)) {}
  const char* name() const override { return "fixed"; }
  bool allows(std::uint32_t h, std::span<const std::uint32_t>, std::uint32_t progress) const override {
    return progress < s_.hyperarcs.size() && s_.hyperarcs[progress] == h;
  }
  std::uint32_t advance(std::uint32_t progress) const override { return progress + 1; }
  const FixedSequence& sequence() const { return s_; }

 private:
  FixedSequence s_;
};

}  // namespace asmplan
