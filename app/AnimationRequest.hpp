// The storyboard `asmplan animate --plan SPEC` plays: best, release:PART,
// recover:CONFIG or tree:IDS. Shared by the command and the golden-frame
// tests so that both play the same scenes.
#pragma once

#include <string>

#include "core/AndOrGraph.hpp"
#include "core/Product.hpp"
#include "core/Storyboard.hpp"

namespace asmplan::app {

struct AnimationScene {
  Storyboard storyboard;
  std::string title;   // the plan, for the caption
  std::string reason;  // set when no such plan exists
};

// Throws InputError for a malformed spec.
AnimationScene animationScene(const AndOrGraph& g, const Product& p, const std::string& spec,
                              const StoryboardOptions& o = {});

}  // namespace asmplan::app
