// What Python sees of one plan (asmplan.Plan) and of one of its steps
// (asmplan.Step): copies of the core's values, the plan keeping its graph
// alive.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/python/Handles.hpp"

namespace asmplan::python {

struct PlanView {
  std::shared_ptr<const GraphHandle> graph;
  Plan plan;
  PlanDirection direction;
};

struct StepView {
  std::uint32_t hyperarc;
  int level;
  Cost weight;
  std::uint32_t parent;
  std::vector<std::uint32_t> children;
  std::string operation, text;
};

}  // namespace asmplan::python
