// Where two meshes interpenetrate in the assembled pose, and what it looks
// like to an engineer: CAD exports model threads and press fits as solids
// that overlap (a bolt's thread inside its nut, a dowel in an undersized
// hole). The surfaces that cross each other are found with FCL; their
// normals tell a fit about an axis (normals across one axis, rotationally
// spread: a press fit; normals on a cone about it: a thread's flanks) from
// an overlap of any other shape (a modelling error). A fit is free along
// its axis once the liaison is made or broken: the planner tests the pair
// with the inner part drawn in towards the axis (core/feasibility/DirectionalBlocking).
#pragma once

#include <string>

#include <Eigen/Core>

#include "core/mesh/Mesh.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

struct Interference {
  enum Shape { Fit, Other };
  Shape shape = Other;
  bool threaded = false;  // a fit whose crossing faces are flanks at an angle to the axis
  // Fit: the axis (unit) and a point on it; Other: the direction in which
  // the crossing region is thinnest.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double radius = 0;  // of the crossing faces about the axis (Fit)
  int inner = 0;      // Fit: 0 when the first mesh is inside (its faces look away from the axis), 1 the second
  double area = 0;    // how much crosses: the length of the crossing curves (twice)
  // How far into each other. Fit: how far the inner part must be drawn in
  // towards the axis for the two to cross no more (0 when no draw up to
  // kFitDepthShare of the radius separates them); otherwise the extent of
  // the crossing region along `axis`.
  double depth = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // of the crossing region
  std::string evidence;                              // in words
};

// Null area when the meshes (global frame, eroded as the blocking test
// erodes them) do not interpenetrate. `step`: the first draw tried for a
// fit (then doubled), a few contact tolerances.
Interference analyseInterference(const TriangleMesh& a, const TriangleMesh& b, double step);

// How deep a fit found from the geometry may be, as a share of its radius.
inline constexpr double kFitDepthShare = 0.4;

// The least of step, 1.5 step, 2.25 step ... and `most` (0: half of
// `inner`'s largest distance from the axis) that draws `inner` clear of
// `outer`, or 0 when `most` does not (it is tried first, then the steps
// are bisected: a deeper draw never meets more); the drawn mesh in `drawn`
// when given.
double fitSeparation(const TriangleMesh& inner, const TriangleMesh& outer, const Eigen::Vector3d& point,
                     const Eigen::Vector3d& axis, double step, double most = 0, TriangleMesh* drawn = nullptr);

// The defect in words for a user, with the one line of product.json that
// accepts it: "A and B interpenetrate ...; to plan it as a fit, add
// \"fit\": {...} to their liaison" or "... add \"overlap\": \"ignore\"".
std::string overlapAdvice(const std::string& a, const std::string& b, const Interference& f);

// The same for parts i and j of a product, from their meshes eroded as the
// blocking test erodes them.
std::string overlapAdvice(const Product& p, int i, int j);

// `m` with every vertex drawn towards the line (point, axis) by `depth`
// (vertices nearer than that land on the line): a threaded or pressed part
// reduced to its core, which slides along its axis in the other part.
TriangleMesh drawnTowardsAxis(const TriangleMesh& m, const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                              double depth);

}  // namespace asmplan
