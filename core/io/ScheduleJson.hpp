// A schedule comparison (core/scheduling/ScheduleRun) as the JSON that
// `asmplan schedule --json` prints (docs/scheduling.md).
#pragma once

#include <nlohmann/json.hpp>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "core/scheduling/ScheduleRun.hpp"

namespace asmplan {

// `r` must be Done (not NoPlan).
nlohmann::ordered_json scheduleJson(const AndOrGraph& g, const Product& p, const ScheduleRequest& q,
                                    const ScheduleResult& r);

}  // namespace asmplan
