// The blocking relation as JSON: what `asmplan blocking --json` prints and
// the Python module's Product.blocking() gives: per direction, the parts
// that block each part, then the overlapping, shallowly overlapping, fitted,
// ignored and interlocked pairs.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/feasibility/DirectionalBlocking.hpp"
#include "core/feasibility/Directions.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

// `wanted`: the directions to list, in order (each in `set`); `interlocked`:
// the pairs interlockedPairs() gives (core/feasibility/Interlock.hpp), or none
// when `set` is not the planner's candidate directions.
nlohmann::ordered_json blockingJson(const Product& p, const DirectionSet& set, const DirectionalBlocking& b,
                                    const std::vector<Eigen::Vector3d>& wanted,
                                    const std::vector<std::pair<int, int>>& interlocked);

}  // namespace asmplan
