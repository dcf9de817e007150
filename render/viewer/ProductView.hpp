// The viewer's 3D view: the product's parts on their storyboard poses under
// a head light, seen along one direction that the user turns, pans and
// zooms. The camera frames every part over the whole plan, or, in an
// animation (ViewerOptions::followSteps), eases from the parts of one step
// to the next while the parts that hide a moving one turn see-through.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <osg/Camera>
#include <osg/MatrixTransform>
#include <osg/StateSet>
#include <osg/ref_ptr>

#include "core/animation/Storyboard.hpp"
#include "core/graph/AndOrGraph.hpp"
#include "core/model/Product.hpp"
#include "render/picture/ProductScene.hpp"
#include "render/viewer/Viewer.hpp"
#include "render/viewer/ViewerLayout.hpp"

namespace asmplan::render {

class ProductView {
 public:
  // The product, the graph, the options and the layout must outlive the view.
  ProductView(const Product& p, const AndOrGraph& g, const ViewerOptions& o, const ViewerLayout& layout);

  // The column's camera, to add to the scene's root.
  osg::Camera* camera() const { return camera_.get(); }

  // New content (its storyboard completed with a chain per part): the
  // parts' tints, see-through and hidden parts, and the framing.
  void show(const ViewerContent& c);
  // The parts where the storyboard has them at time t and the camera
  // placed, the drawing kept between the panels that cover the top and the
  // bottom shares of the view's height.
  void draw(const Storyboard& sb, double t, double topShare, double bottomShare);

  // A mouse drag of (dx, dy) output pixels: turns the view, or pans it
  // with the product following the mouse.
  void turn(double dx, double dy);
  void pan(double dx, double dy);
  void zoomBy(double factor);
  void reset();  // no turn, no pan, zoom 1

 private:
  void frame(const ViewerContent& c);
  const std::vector<Eigen::Vector3d>* framedAt(const Storyboard& sb, double t, std::vector<Eigen::Vector3d>& scratch) const;
  void placeCamera(const Storyboard& sb, double t, double topShare, double bottomShare);
  void ghostHiders(const Storyboard& sb, double t);
  Eigen::Vector3d viewDirection() const;

  const Product& p_;
  const AndOrGraph& g_;
  const ViewerOptions& o_;
  const ViewerLayout& layout_;
  ProductScene scene_;
  osg::ref_ptr<osg::Camera> camera_;
  std::vector<osg::ref_ptr<osg::MatrixTransform>> transforms_;
  std::vector<osg::ref_ptr<osg::StateSet>> baseState_;  // each part's state, before any ghosting
  std::vector<char> ghosted_;
  // The framing of what moves: every corner at sampled moments; and, with
  // followSteps, per storyboard step the corners of its parent's parts over
  // the step, and those of the assembled whole for the end.
  std::vector<Eigen::Vector3d> reach_;
  std::vector<std::vector<Eigen::Vector3d>> stepReach_;
  std::vector<Eigen::Vector3d> finalReach_;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  double radius_ = 1;
  // The user's turn, zoom and pan (world units along the view's right and up).
  double yaw_ = 0, pitch_ = 0, zoom_ = 1;
  Eigen::Vector2d pan_ = Eigen::Vector2d::Zero();
  double halfW_ = 1, halfH_ = 1;  // the last frame's half extents (world units)
};

}  // namespace asmplan::render
