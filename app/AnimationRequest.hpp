// The storyboard `asmplan animate --plan SPEC` plays: best, release:PART,
// recover:CONFIG or tree:IDS. Shared by the command and the golden-frame
// tests so that both play the same scenes.
#pragma once

#include <string>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "core/animation/Storyboard.hpp"

namespace asmplan::app {

struct AnimationScene {
  Storyboard storyboard;
  std::string title;   // the plan, for the caption
  std::string reason;  // set when no such plan exists
};

// `broken` (recover: only) names the block that fell apart, a union of
// blocks of the configuration that was assembled; empty: the whole product.
// Throws InputError for a malformed spec or block.
AnimationScene animationScene(const AndOrGraph& g, const Product& p, const std::string& spec,
                              const StoryboardOptions& o = {}, const std::string& broken = "");

}  // namespace asmplan::app
