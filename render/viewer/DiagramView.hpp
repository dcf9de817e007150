// The viewer's diagram column: the AND/OR diagram with the plan shown
// highlighted and the running step's hyperarc drawn over it, in a window
// that follows the running step (or the marked nodes) until the user pans
// or zooms it. The diagram is painted into a texture only when it changes
// (new content, a pan, a zoom, another step); each frame shows that texture
// on one quad.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <osg/Camera>
#include <osg/Node>
#include <osg/Texture2D>
#include <osg/ref_ptr>

#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "render/diagram/DiagramPainter.hpp"
#include "render/viewer/Viewer.hpp"
#include "render/viewer/ViewerLayout.hpp"

namespace asmplan::render {

class DiagramView {
 public:
  // The product, the graph and the layout must outlive the view. Without
  // layout.split the column is never drawn.
  DiagramView(const Product& p, const AndOrGraph& g, const ViewerLayout& layout);

  // The column's camera, and the camera that paints the texture (null
  // without the column), to add to the scene's root.
  osg::Camera* camera() const { return camera_.get(); }
  osg::Camera* textureCamera() const { return rtt_.get(); }

  // New content: repainted at the next draw, the window following it again
  // (at the zoom chosen).
  void show();
  // Lays the column out for the content at time t: repainted when the
  // content is new or the zoom has moved far from the one its text was
  // sized for (not while `dragging`), the running step drawn over it.
  void draw(const ViewerContent& c, double t, bool dragging);

  // The diagram node under an output pixel, or -1, as last drawn.
  long long nodeAt(double x, double y) const;
  // A mouse drag of (dx, dy) output pixels; the wheel's factor about the
  // output pixel (x, y). Either stops the window following.
  void drag(double dx, double dy);
  void zoomAt(double x, double y, double factor);
  void reset();  // zoom 1, following again

 private:
  void setupTexture();
  void paint(const ViewerContent& c);
  void paintRunning(const ViewerContent& c, int step);
  void follow(const ViewerContent& c, double t, int step);
  void window(double& cx, double& cy, double& hw, double& hh) const;
  double fitScale() const;
  double baseScale() const;
  double viewScale() const { return baseScale() * zoom_; }

  const Product& p_;
  const AndOrGraph& g_;
  const ViewerLayout& layout_;
  DiagramPainter painter_;
  osg::ref_ptr<osg::Camera> camera_, rtt_;
  osg::ref_ptr<osg::Texture2D> texture_;
  std::array<double, 4> rttWindow_{};
  bool rttDirty_ = true;
  DiagramPicture diagram_;
  osg::ref_ptr<osg::Node> diagramNode_;
  osg::ref_ptr<osg::Node> overlayNode_;  // the running step over it
  int shownStep_ = -2;                   // the step the overlay shows; -2: none yet
  double zoomBuilt_ = 1;                 // the zoom its text was sized for
  // Zoom about the picture's centre and a shift in points.
  double zoom_ = 1;
  Eigen::Vector2d pan_ = Eigen::Vector2d::Zero();
  bool follows_ = true;
};

}  // namespace asmplan::render
