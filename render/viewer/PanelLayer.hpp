// The viewer's panels in the picture: an ImGui context of its own (no ini or
// log file, no blinking cursor, the viewer's keys mapped, DejaVu Sans sized
// to the frame height) and a camera that draws the frame last laid out in
// it after the scene, inside OSG's draw traversal, so that the panels land
// in the read-back like the rest.
#pragma once

#include <osg/Camera>
#include <osg/ref_ptr>

#include "render/gl/OffscreenRenderer.hpp"

struct ImGuiContext;

namespace asmplan::render {

class PanelLayer {
 public:
  // `height` is the frame's (the text follows it), `supersampling` the
  // renderer's. Makes the renderer's GL context current to create the font
  // texture; throws RenderError when it cannot.
  PanelLayer(OffscreenRenderer& renderer, int height, int supersampling);
  ~PanelLayer();
  PanelLayer(const PanelLayer&) = delete;
  PanelLayer& operator=(const PanelLayer&) = delete;

  // Makes this layer's context ImGui's current one, for laying out a frame.
  void makeCurrent() const;
  // The panels cover a frame of this many pixels (after supersampling).
  void fit(int width, int height);
  // The camera to add to the scene's root.
  osg::Camera* camera() const { return camera_.get(); }

 private:
  OffscreenRenderer& renderer_;
  ImGuiContext* context_ = nullptr;
  osg::ref_ptr<osg::Camera> camera_;
};

}  // namespace asmplan::render
