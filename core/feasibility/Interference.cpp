#include "core/feasibility/Interference.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/mesh/CollisionQueries.hpp"
#include "core/support/FixedText.hpp"
#include "core/mesh/MeshErosion.hpp"

namespace asmplan {

namespace {

// The curves along which two meshes' surfaces cross, as the segments where
// pairs of their triangles meet: each segment weighs both triangles'
// normals by its length (so coarse triangles count no more than fine ones),
// and its midpoint lies on the curve.
struct Crossing {
  std::vector<Eigen::Vector3d> normal, centre;
  std::vector<double> area;  // the weight: the segment's length
  std::vector<int> mesh;     // 0 or 1
  std::vector<Eigen::Vector3d> ends;
};

// Where triangle (a0, a1, a2) crosses triangle (b0, b1, b2): the segment of
// the line where their planes meet that lies in both, or false.
bool crossingSegment(const std::array<Eigen::Vector3d, 3>& a, const std::array<Eigen::Vector3d, 3>& b,
                     Eigen::Vector3d& p, Eigen::Vector3d& q) {
  const Eigen::Vector3d na = (a[1] - a[0]).cross(a[2] - a[0]), nb = (b[1] - b[0]).cross(b[2] - b[0]);
  const Eigen::Vector3d dir = na.cross(nb);
  if (dir.squaredNorm() < 1e-24 * na.squaredNorm() * nb.squaredNorm()) return false;  // parallel planes
  // The piece of one triangle's boundary on the other's plane, as an interval along dir.
  auto interval = [&](const std::array<Eigen::Vector3d, 3>& t, const Eigen::Vector3d& n, const Eigen::Vector3d& o,
                      double& lo, double& hi, Eigen::Vector3d& plo, Eigen::Vector3d& phi) {
    double s[3];
    for (int k = 0; k < 3; ++k) s[k] = n.dot(t[static_cast<std::size_t>(k)] - o);
    lo = 1e300, hi = -1e300;
    int found = 0;
    for (int k = 0; k < 3; ++k) {
      const int m = (k + 1) % 3;
      const double sk = s[k], sm = s[m];
      if ((sk > 0 && sm > 0) || (sk < 0 && sm < 0) || sk == sm) continue;
      const Eigen::Vector3d x = t[static_cast<std::size_t>(k)] + (sk / (sk - sm)) * (t[static_cast<std::size_t>(m)] - t[static_cast<std::size_t>(k)]);
      const double u = dir.dot(x);
      if (u < lo) lo = u, plo = x;
      if (u > hi) hi = u, phi = x;
      ++found;
    }
    return found > 0;
  };
  double alo, ahi, blo, bhi;
  Eigen::Vector3d palo, pahi, pblo, pbhi;
  if (!interval(a, nb, b[0], alo, ahi, palo, pahi) || !interval(b, na, a[0], blo, bhi, pblo, pbhi)) return false;
  if (std::max(alo, blo) >= std::min(ahi, bhi)) return false;
  p = alo > blo ? palo : pblo;
  q = ahi < bhi ? pahi : pbhi;
  return true;
}

// The share of the area whose normals, seen along `axis`, fall into the
// busiest `bins` of 36 azimuth sectors of 10 degrees: near 1 for a few flat
// faces, about bins/36 for faces spread all around.
double azimuthConcentration(const Crossing& c, const Eigen::Vector3d& axis, int bins) {
  const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
  std::vector<double> sector(36, 0.0);
  double total = 0;
  for (std::size_t k = 0; k < c.normal.size(); ++k) {
    const double x = c.normal[k].dot(u), y = c.normal[k].dot(w);
    if (x * x + y * y < 1e-6) continue;
    const double angle = std::atan2(y, x) + 3.14159265358979323846;  // 0..2 pi
    sector[static_cast<std::size_t>(std::min(35.0, angle / (2 * 3.14159265358979323846) * 36))] += c.area[k];
    total += c.area[k];
  }
  if (total <= 0) return 1;
  std::sort(sector.rbegin(), sector.rend());
  double top = 0;
  for (int k = 0; k < bins; ++k) top += sector[static_cast<std::size_t>(k)];
  return top / total;
}

}  // namespace

Interference analyseInterference(const TriangleMesh& a, const TriangleMesh& b, double step) {
  Interference out;
  const CollisionQueries& queries = collisionQueries();
  const auto ma = queries.model(a.vertices, a.triangles, BoundingVolume::ObbRss);
  const auto mb = queries.model(b.vertices, b.triangles, BoundingVolume::ObbRss);
  CollisionQuery query;
  query.most = 1u << 20;  // every crossing pair of triangles (a thread has thousands)
  std::vector<CollisionContact> contacts;
  if (!queries.collide(*ma, Eigen::Isometry3d::Identity(), *mb, Eigen::Isometry3d::Identity(), query, &contacts)) return out;

  Crossing c;
  auto corners = [](const TriangleMesh& m, std::intptr_t id) {
    const auto& t = m.triangles[static_cast<std::size_t>(id)];
    return std::array<Eigen::Vector3d, 3>{m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
  };
  for (const CollisionContact& contact : contacts) {
    if (contact.first < 0 || contact.second < 0 || static_cast<std::size_t>(contact.first) >= a.triangles.size() ||
        static_cast<std::size_t>(contact.second) >= b.triangles.size())
      continue;
    const auto ta = corners(a, contact.first), tb = corners(b, contact.second);
    Eigen::Vector3d p, q;
    if (!crossingSegment(ta, tb, p, q)) continue;
    const double length = (q - p).norm();
    if (!(length > 0)) continue;
    for (int m = 0; m < 2; ++m) {
      const auto& t = m == 0 ? ta : tb;
      c.normal.push_back((t[1] - t[0]).cross(t[2] - t[0]).normalized());
      c.area.push_back(length);
      c.centre.push_back((p + q) / 2);
      c.mesh.push_back(m);
    }
    c.ends.push_back(p);
    c.ends.push_back(q);
  }
  double total = 0;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < c.normal.size(); ++k) {
    scatter += c.area[k] * c.normal[k] * c.normal[k].transpose();
    centre += c.area[k] * c.centre[k];
    total += c.area[k];
  }
  if (!(total > 0)) {  // only degenerate triangles cross: a touch at an edge
    out.area = 1e-300;
    out.evidence = "the meshes cross only where their triangles touch edge to edge";
    return out;
  }
  out.area = total;
  out.centre = centre / total;
  scatter /= total;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);  // ascending
  const Eigen::Vector3d lambda = eig.eigenvalues();
  const auto& vertsOf = [&](int which) -> const TriangleMesh& { return which == 0 ? a : b; };

  // Rotational symmetry about one eigenvector: the other two eigenvalues
  // alike (normals across an axis: 0, 1/2, 1/2; a thread's flanks at 60
  // degrees to it: 1/4, 3/8, 3/8), and the normals spread all around it.
  for (int odd : {0, 2}) {
    const double p = lambda[odd == 0 ? 1 : 0], q = lambda[odd == 0 ? 2 : 1];
    if (std::abs(p - q) > 0.2 * (p + q) / 2 + 0.02 || std::abs(lambda[odd] - (p + q) / 2) < 0.08) continue;
    const Eigen::Vector3d axis = eig.eigenvectors().col(odd).normalized();
    if (azimuthConcentration(c, axis, 12) > 0.75) continue;  // a few flat faces, not a round fit
    // The axis through the centre of the circle the crossing faces lie on (Kasa's fit).
    const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < c.centre.size(); ++k) {
      const double x = c.centre[k].dot(u), y = c.centre[k].dot(w);
      const Eigen::Vector3d row(x, y, 1);
      A += c.area[k] * row * row.transpose();
      rhs += c.area[k] * row * -(x * x + y * y);
    }
    const Eigen::Vector3d s = A.ldlt().solve(rhs);
    const double cx = -s[0] / 2, cy = -s[1] / 2;
    if (!std::isfinite(cx) || !std::isfinite(cy)) continue;
    out.axis = axis;
    out.point = cx * u + cy * w + out.centre.dot(axis) * axis;
    auto radial = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d {
      const Eigen::Vector3d d = v - out.point;
      return d - d.dot(axis) * axis;
    };
    // Which mesh is inside: its crossing faces look away from the axis.
    double outward[2] = {0, 0}, up[2] = {0, 0}, down[2] = {0, 0}, side[2] = {0, 0}, weight[2] = {0, 0}, r = 0;
    for (std::size_t k = 0; k < c.normal.size(); ++k) {
      const int m = c.mesh[k];
      const Eigen::Vector3d rv = radial(c.centre[k]);
      const double len = rv.norm();
      if (len > 0) outward[m] += c.area[k] * c.normal[k].dot(rv / len);
      const double a = c.normal[k].dot(axis);
      if (std::abs(a) > 0.2 && std::abs(a) < 0.9) (a > 0 ? up[m] : down[m]) += c.area[k];  // on flanks
      if (std::abs(a) < 0.2) side[m] += c.area[k];
      weight[m] += c.area[k];
      r += c.area[k] * len;
    }
    out.inner = outward[0] >= outward[1] ? 0 : 1;
    out.radius = r / total;
    // A thread crosses on the flanks of both parts, facing both ways along
    // the axis; a press fit where the inner part's side meets the ends of
    // the outer part's bore.
    out.threaded = true;
    for (int m = 0; m < 2; ++m)
      out.threaded = out.threaded && up[m] + down[m] > 0.3 * weight[m] && std::min(up[m], down[m]) >= 0.4 * std::max(up[m], down[m]);
    // A thread is cut a fraction of its radius deep (a wood screw's about a
    // third); a press fit's interference is far less.
    const double most = kFitDepthShare * out.radius;
    out.depth = fitSeparation(vertsOf(out.inner), vertsOf(1 - out.inner), out.point, axis, step, most);
    if (out.depth == 0)
      if (const double other = fitSeparation(vertsOf(1 - out.inner), vertsOf(out.inner), out.point, axis, step, most);
          other > 0)
        out.depth = other, out.inner = 1 - out.inner;
    // Pressed in, the inner part crosses on its cylindrical side (a face
    // across the axis crossing, such as a hub's end in a conical floor, is
    // no fit).
    const bool cylinder = side[out.inner] >= 0.8 * weight[out.inner];
    if (out.depth > 0 && (out.threaded || cylinder)) {
      out.shape = Interference::Fit;
      out.evidence = std::string(out.threaded ? "the crossing faces are a thread's flanks about one axis (a modelled thread"
                                              : "the crossing faces turn about one axis (a press fit") +
                     ", radius " + fixedText(out.radius, 2) + ", " + fixedText(out.depth, 2) + " deep)";
      return out;
    }
    out.threaded = false;
    out.evidence = out.depth > 0 ? "the crossing faces turn about one axis, but are neither a thread's flanks nor the "
                                   "side of a cylinder pressed into a bore: not a thread or a press fit"
                                 : "the crossing faces turn about one axis, but drawing either part in towards it by " +
                                       fixedText(most, 2) + " (" + fixedText(100 * kFitDepthShare, 0) + "% of their radius " +
                                       fixedText(out.radius, 2) + ") does not free them: not a thread or a press fit";
    break;
  }
  // Where the overlap is thinnest: the direction of least spread of the
  // crossing faces, and their extent along it.
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < c.centre.size(); ++k)
    spread += c.area[k] * (c.centre[k] - out.centre) * (c.centre[k] - out.centre).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> thin(spread);
  const Eigen::Vector3d dir = thin.eigenvectors().col(0).normalized();
  double lo = 1e300, hi = -1e300;
  for (const auto& x : c.ends) lo = std::min(lo, x.dot(dir)), hi = std::max(hi, x.dot(dir));
  if (out.evidence.empty()) {
    out.evidence = "the crossing faces are neither one plane nor turned about one axis (normal spread " +
                   fixedText(lambda[0], 2) + ", " + fixedText(lambda[1], 2) + ", " + fixedText(lambda[2], 2) + ")";
  }
  out.axis = dir;
  out.depth = hi - lo;
  return out;
}

double fitSeparation(const TriangleMesh& inner, const TriangleMesh& outer, const Eigen::Vector3d& point,
                     const Eigen::Vector3d& axis, double step, double most, TriangleMesh* drawn) {
  double reach = 0;
  for (const auto& v : inner.vertices) {
    const Eigen::Vector3d d = v - point;
    reach = std::max(reach, (d - d.dot(axis) * axis).norm());
  }
  if (!(step > 0)) return 0;
  const auto fixedModel = collisionQueries().model(outer.vertices, outer.triangles, BoundingVolume::Obb);
  if (most <= 0) most = 0.5 * reach;
  auto frees = [&](double depth, TriangleMesh* m) {
    *m = drawnTowardsAxis(inner, point, axis, depth);
    return !collides(collisionQueries().model(m->vertices, m->triangles, BoundingVolume::Obb), fixedModel);
  };
  // A lesser draw only leaves the inner part wider: when `most` does not
  // free them none does (most pairs that are no fit end there, after one
  // test), and the least draw that does is found by bisecting the steps.
  std::vector<double> depths;
  for (double depth = step; depth < most; depth *= 1.5) depths.push_back(depth);
  depths.push_back(most);
  TriangleMesh best;
  if (!frees(most, &best)) return 0;
  std::size_t lo = 0, hi = depths.size() - 1;  // depths[hi] frees them
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    TriangleMesh m;
    if (frees(depths[mid], &m)) hi = mid, best = std::move(m);
    else lo = mid + 1;
  }
  if (drawn) *drawn = std::move(best);
  return depths[hi];
}

std::string overlapAdvice(const std::string& a, const std::string& b, const Interference& f) {
  std::string s = a + " and " + b + " interpenetrate in the assembled pose (" + f.evidence + ")";
  if (f.shape == Interference::Fit)
    return s + ": they block each other in every direction; to plan it as a " + (f.threaded ? "thread" : "press fit") +
           ", add \"fit\": {\"axis\": " + vectorText(f.axis) + ", \"point\": " + vectorText(f.point) +
           "} to their liaison in product.json";
  s += ", " + fixedText(f.depth, 2) + " thick along " + vectorText(f.axis) + " around " + vectorText(f.centre);
  return s + ": they block each other in every direction; fix the meshes, or if the overlap is a modelling error, add "
             "\"overlap\": \"ignore\" to their liaison in product.json (then they never block each other)";
}

std::string overlapAdvice(const Product& p, int i, int j) {
  const Part& a = p.parts[static_cast<std::size_t>(i)];
  const Part& b = p.parts[static_cast<std::size_t>(j)];
  const Interference f = analyseInterference(erode(a.mesh->transformed(a.pose), p.contactTolerance / 2),
                                             erode(b.mesh->transformed(b.pose), p.contactTolerance / 2),
                                             4 * p.contactTolerance);
  return overlapAdvice(a.name, b.name, f);
}

TriangleMesh drawnTowardsAxis(const TriangleMesh& m, const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                              double depth) {
  TriangleMesh out = m;
  for (auto& v : out.vertices) {
    const Eigen::Vector3d d = v - point;
    const Eigen::Vector3d r = d - d.dot(axis) * axis;
    const double len = r.norm();
    if (len > 0) v -= r * (std::min(depth, len) / len);
  }
  return out;
}

}  // namespace asmplan
