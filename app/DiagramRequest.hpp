// What `asmplan render` draws, from its --highlight and --tree specs: the
// one place that turns plan selections into diagram options, shared by the
// command and the golden-image tests so that both draw the same scenes.
#pragma once

#include <string>
#include <vector>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "render/diagram/Diagram.hpp"

namespace asmplan::app {

struct DiagramRequest {
  std::vector<std::string> highlights;  // specs, see PlanSelection.hpp
  std::string tree;                     // a spec, or empty
};

// The diagram options, or `reason` set (and no options worth drawing) when
// a named plan does not exist. Throws InputError for malformed specs.
render::DiagramOptions diagramOptions(const AndOrGraph& g, const Product& p, const DiagramRequest& r,
                                      std::string& reason);

}  // namespace asmplan::app
