// The least number of actions a workstation needs to assemble the product
// when its parts arrive in a known order (concepts §6). M manipulators and
// an unbounded buffer; actions acquire, buffer, retrieve and mate, one each;
// the mates are those the plan representation (a MateRule) allows.
//
// The search is exact: the cost to finish from a workstation state (the
// subassemblies held and buffered, the rule's counter) and the parts still
// to come, in order, memoised. The buffer and retrieve actions are implied
// between mates and acquires (Workstation.cpp says why that loses nothing),
// so the states are few. The memo is kept from one order to the next: orders
// that end alike (all orders, or many samples) share every state after the
// point where they agree.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/graph/JoinIndex.hpp"
#include "core/scheduling/MateRule.hpp"

namespace asmplan {

struct WorkstationAction {
  enum Kind : std::uint8_t { Acquire, Buffer, Retrieve, Mate };
  Kind kind = Acquire;
  std::uint32_t item = 0;  // the node taken or put down, or the hyperarc of a mate
};

// "acquire cap", "buffer cap+stick", "mate cap+receptacle|stick".
std::string actionText(const AndOrGraph& g, const WorkstationAction& a);

// Thrown when a search would hold more states than allowed.
class WorkstationLimit : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Workstation {
 public:
  // arms: 2 to 8. maxStates bounds the memo (it is emptied between orders
  // when full; one order that needs more throws WorkstationLimit).
  Workstation(const JoinIndex& joins, const MateRule& rule, int arms, std::size_t maxStates);
  // The index and the rule are kept by reference: no temporaries.
  Workstation(const JoinIndex&&, const MateRule&, int, std::size_t) = delete;
  Workstation(const JoinIndex&, const MateRule&&, int, std::size_t) = delete;

  // The least actions that complete the product when the parts (indices,
  // each exactly once) arrive in `order`; nullopt when the rule cannot
  // complete it. With `trace`, also one schedule reaching that figure.
  std::optional<int> leastActions(std::span<const int> order, std::vector<WorkstationAction>* trace = nullptr);

  // States evaluated by the searches so far (for benchmarks and tests).
  std::size_t statesEvaluated() const { return evaluated_; }

 private:
  struct State;
  struct Move;
  template <typename F>
  void forEachMove(const State& s, std::span<const int> rest, F&& f) const;
  std::int32_t costToGo(const State& s, std::span<const int> rest);
  std::uint32_t* lookup(const State& s, std::span<const int> rest, bool& found);
  void grow();

  const JoinIndex& joins_;
  const AndOrGraph& g_;
  const MateRule& rule_;
  int arms_;
  std::size_t maxStates_;
  int n_;
  std::size_t keyWords_;
  std::vector<std::uint32_t> single_;  // part -> its node
  // The memo: open addressing; each entry is keyWords_ words of key, then the cost.
  std::vector<std::uint32_t> entries_;
  std::vector<std::uint32_t> slots_;
  std::size_t size_ = 0;
  std::size_t evaluated_ = 0;
};

}  // namespace asmplan
