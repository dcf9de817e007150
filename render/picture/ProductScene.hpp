// The product's parts as OSG geometry in the assembled pose, with their
// colours and a material, and cameras that frame any subassembly from one
// common view direction. Internal to render/.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <osg/Group>
#include <osg/Matrixd>

#include "core/model/PartSet.hpp"
#include "core/model/Product.hpp"

namespace asmplan::render {

class ProductScene {
 public:
  explicit ProductScene(const Product& p);

  // The parts of s (shared geometry), in the assembled pose.
  osg::ref_ptr<osg::Group> subassembly(const PartSet& s) const;
  // One part's node: move it with a transform above it.
  osg::Node* part(int i) const { return parts_[static_cast<std::size_t>(i)].get(); }
  int partCount() const { return static_cast<int>(parts_.size()); }

  // The direction the camera looks along (from the eye into the scene):
  // from the front, right and above, z up.
  static Eigen::Vector3d viewDirection();

  // View and orthographic projection that fit s, seen along viewDirection(),
  // into an image of the given aspect ratio (width / height), with a margin.
  // With halfSize > 0 the view is that many units from its centre to its
  // nearer edge whatever s is: one scale for every subassembly.
  void frame(const PartSet& s, double aspect, osg::Matrixd& view, osg::Matrixd& projection,
             double margin = 0.08, double halfSize = 0) const;
  // The half size that frame() would give s (the larger half extent).
  double halfSize(const PartSet& s) const;

 private:
  std::vector<osg::ref_ptr<osg::Node>> parts_;
  std::vector<std::vector<Eigen::Vector3d>> hull_;  // per part: its vertices in the global frame, thinned
};

}  // namespace asmplan::render
