// Which mates a plan representation lets a workstation make (concepts §6):
// a fixed sequence, a precedence diagram over liaisons, or the AND/OR graph.
// A mate is always a hyperarc of the AND/OR graph (a feasible operation);
// the representation decides which of those it allows at a given moment.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace asmplan {

class MateRule {
 public:
  virtual ~MateRule() = default;

  // "fixed", "precedence" or "andor".
  virtual const char* name() const = 0;

  // Whether hyperarc h may join its children now. `blocks` are every
  // subassembly made so far (held, buffered, and single parts that have
  // arrived), as AND/OR node ids; `progress` is the rule's own counter.
  virtual bool allows(std::uint32_t h, std::span<const std::uint32_t> blocks, std::uint32_t progress) const = 0;

  // The counter after mate h (the fixed sequence counts its steps).
  virtual std::uint32_t advance(std::uint32_t progress) const { return progress; }
};

// The AND/OR graph allows every hyperarc whose children are held.
class AndOrRule final : public MateRule {
 public:
  const char* name() const override { return "andor"; }
  bool allows(std::uint32_t, std::span<const std::uint32_t>, std::uint32_t) const override { return true; }
};

}  // namespace asmplan
