#include "render/viewer/ColumnCamera.hpp"

namespace asmplan::render {

osg::ref_ptr<osg::Camera> columnCamera(int order) {
  auto cam = osg::ref_ptr<osg::Camera>(new osg::Camera);
  cam->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  cam->setRenderOrder(osg::Camera::POST_RENDER, order);
  cam->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  cam->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  cam->setAllowEventFocus(false);
  return cam;
}

}  // namespace asmplan::render
