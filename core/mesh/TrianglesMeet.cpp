#include "core/mesh/TrianglesMeet.hpp"

#include <fcl/narrowphase/detail/traversal/collision/intersect.h>

// FCL's headers declare these instances extern (libfcl holds them); defined
// here from the same templates, the test calls nothing in libfcl.
template class fcl::detail::Intersect<double>;
template class fcl::detail::PolySolver<double>;
template void fcl::normalize<double>(fcl::Vector3<double>& v, bool* signal);

namespace asmplan {

bool trianglesMeet(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                   const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  return fcl::detail::Intersect<double>::intersect_Triangle(a0, a1, a2, b0, b1, b2);
}

}  // namespace asmplan
