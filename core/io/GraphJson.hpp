// The JSON form of an AND/OR graph and its counts (the contract in
// docs/graph-json.md). Deterministic: the same graph gives the same bytes.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/graph/AndOrGraph.hpp"
#include "core/counting/Counts.hpp"
#include "core/model/Product.hpp"
#include "core/counting/StateGraph.hpp"

namespace asmplan {

// {"nodes": N, "hyperarcs": H, "trees": "...", "sequences": "...", "states": "..."}
nlohmann::ordered_json countsJson(const GraphCounts& c);

// Streams the whole graph; `product` supplies the split overrides, which are
// listed, and which mark the hyperarcs they allowed. With `states`, the graph
// of assembly states is included as "state_graph".
void writeGraphJson(std::ostream& out, const AndOrGraph& g, const GraphCounts& counts, const Product& product,
                    const StateGraph* states = nullptr);

// A direction vector as JSON numbers, shortest round-trip form, no "-0".
std::string vectorJson(const Eigen::Vector3d& v);

}  // namespace asmplan
