// A plan played on the 3D product, headless: each frame of a Storyboard
// drawn with the product's meshes and colours, soft lighting and a camera
// that keeps every moving part in view, with Dear ImGui panels drawn into
// the same frame (a caption per step, a timeline, the product's name).
// With `split`, the AND/OR diagram stands beside the 3D view with the plan
// and the hyperarc being played highlighted.
#pragma once

#include <functional>
#include <memory>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "core/animation/Storyboard.hpp"
#include "render/gl/Image.hpp"

namespace asmplan::render {

struct AnimationOptions {
  int width = 1280, height = 720;
  double fps = 30;
  int antialias = 2;   // supersampling factor, 1 to 4
  bool orbit = false;  // turn the view slowly about the vertical
  bool overlay = true; // the ImGui caption and timeline
  bool split = false;  // the AND/OR diagram beside the 3D view, the running hyperarc highlighted
  std::string title;   // the plan, for the caption: "best plan, cost 11"
  // The camera follows the running step (render/viewer/Viewer.hpp: followSteps);
  // false: it frames every part over the whole plan.
  bool followSteps = true;
  Eigen::Vector3d viewDirection = Eigen::Vector3d::Zero();  // zero: the three-quarter view
  // For the interactive viewer: a text panel at the top right, parts shown
  // (none: all), parts drawn in a colour (RGB 0..1), diagram nodes marked.
  std::string panelTitle;
  std::vector<std::string> panel;
  PartSet shown;
  std::vector<std::pair<PartSet, std::array<float, 3>>> tints;
  std::vector<std::uint32_t> markedNodes;
};

class AnimationRenderer {
 public:
  // Throws RenderError when the machine cannot render offscreen.
  AnimationRenderer(const Product& p, const AndOrGraph& g, const Storyboard& sb, const AnimationOptions& o);
  ~AnimationRenderer();

  int frameCount() const;
  double timeOf(int frame) const;
  // The frame at t seconds; reuse: an earlier frame no longer needed.
  Image frame(double t, Image reuse = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asmplan::render
