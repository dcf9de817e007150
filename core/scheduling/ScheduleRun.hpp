// A whole schedule comparison, as `asmplan schedule` and the Python module's
// Graph.schedule() run it: the fixed sequence and the precedence diagram
// (given, or those of the best plan), the arrival orders (given, all of them
// up to 8 parts, else a sample of 1000), and for each order the least
// workstation actions of the three representations (docs/scheduling.md),
// optionally with the online policy's and the actions themselves.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "core/scheduling/ArrivalOrders.hpp"
#include "core/scheduling/FixedSequence.hpp"
#include "core/scheduling/PrecedenceDiagram.hpp"
#include "core/scheduling/RepresentationComparison.hpp"
#include "core/scheduling/Workstation.hpp"
#include "core/support/Deadline.hpp"

namespace asmplan {

// The texts are those of the command's options, and so are the names in
// the messages of their errors (--fixed, --precedence, --orders,
// --max-states, --time-limit).
struct ScheduleRequest {
  int arms = 2;
  std::string fixed, precedence;  // "": the best plan's
  std::string orders;             // "": all up to 8 parts, else sample:1000:1
  bool online = false;            // also the online policy (no look-ahead)
  bool actions = false;           // keep each schedule's actions
  std::size_t maxStates = 5000000;
  Deadline deadline;              // when it runs out, the orders done are the result
};

struct ScheduleFigure {
  std::optional<int> actions;  // nullopt: the representation cannot complete
  std::vector<WorkstationAction> trace;
};

struct ScheduleResult {
  enum class Status { Done, NoPlan };
  Status status = Status::Done;
  std::string noPlanReason;  // with NoPlan: why the best plan (the default sequence) does not exist
  std::string ordersText;    // the orders as resolved: all, sample:K:SEED, or the listed ones
  FixedSequence sequence;
  PrecedenceDiagram diagram;
  std::vector<ArrivalOrder> orders;                   // those done
  std::vector<std::array<ScheduleFigure, 3>> exact;   // [order][representation]
  std::vector<std::array<ScheduleFigure, 3>> online;  // with `online`
  std::array<std::string, 3> obstacles;  // why a representation cannot complete, "" when it can
  std::size_t requested = 0;             // orders asked for
  std::string partial;                   // why only some were done ("" when all were)

  // The average over the orders that complete; nullopt when none does.
  std::optional<double> average(std::size_t representation, bool onlinePolicy = false) const;
  // "all", "sample:K:SEED" or "listed".
  std::string ordersKind() const;
};

// Throws InputError for a product of more than 64 parts, bad sequences,
// diagrams or orders, a search beyond maxStates, or a deadline that runs out
// before the first order.
ScheduleResult scheduleArrivalOrders(const AndOrGraph& g, const Product& p, const ScheduleRequest& r);

}  // namespace asmplan
