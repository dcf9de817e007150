// A camera that draws one column of the viewer's frame (the 3D view, the
// diagram) after the main pass, in absolute coordinates, with near and far
// planes of its own and no part in event handling.
#pragma once

#include <osg/Camera>
#include <osg/ref_ptr>

namespace asmplan::render {

// `order`: among the columns, the later drawn over the earlier.
osg::ref_ptr<osg::Camera> columnCamera(int order);

}  // namespace asmplan::render
