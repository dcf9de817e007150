// Whether two triangles meet: FCL's triangle-triangle test, the one its
// collision trees run, compiled from FCL's headers into the core so that
// the blocking relation (core/mesh/FrameTree.hpp) runs without loading
// libfcl. Internal to core.
#pragma once

#include <Eigen/Core>

namespace asmplan {

bool trianglesMeet(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                   const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

}  // namespace asmplan
