// Why a split is feasible or not, as JSON: what `asmplan explain --json`
// prints and the Python module's Product.explain() gives.
#pragma once

#include <nlohmann/json.hpp>

#include "core/graph/ProductAnalysis.hpp"
#include "core/graph/SplitExplanation.hpp"

namespace asmplan {

nlohmann::ordered_json explanationJson(const ProductAnalysis& a, const SplitExplanation& e);

}  // namespace asmplan
