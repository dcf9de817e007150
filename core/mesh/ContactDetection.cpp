#include "core/mesh/ContactDetection.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/mesh/CollisionQueries.hpp"
#include "core/support/FixedText.hpp"

namespace asmplan {

namespace {

// The triangles of `m` (within `box`) whose centre lies within `tol` of the
// other part's surface: their unit normals and areas.
void touching(const TriangleMesh& m, const Eigen::AlignedBox3d& box, const CollisionModel& other, double tol,
              std::vector<Eigen::Vector3d>& normals, std::vector<double>& areas, std::vector<Eigen::Vector3d>& centres) {
  std::vector<Eigen::Vector3d> candidates, crossed;  // centres, and twice-area normals
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d &p0 = m.vertices[t[0]], &p1 = m.vertices[t[1]], &p2 = m.vertices[t[2]];
    const Eigen::Vector3d c = (p0 + p1 + p2) / 3;
    if (!box.contains(c)) continue;
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    if (n.norm() <= 0) continue;
    candidates.push_back(c);
    crossed.push_back(n);
  }
  const std::vector<char> near = collisionQueries().ballsMeet(candidates, tol, other);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (!near[k]) continue;
    const double area = crossed[k].norm() / 2;
    normals.push_back(crossed[k] / (2 * area));
    areas.push_back(area);
    centres.push_back(candidates[k]);
  }
}

// Side faces on a few flat sides around `axis` (a square tenon, a key, a
// panel in a groove): a prismatic contact, free only along the axis. A
// meshed cylinder has many sides a few degrees apart; these face at most
// four directions up to sign (eight sides), each at least 40 degrees from
// the others, each side over 5% of the side area.
bool prismatic(Contact& c, const Eigen::Vector3d& axis, const std::vector<Eigen::Vector3d>& normals,
               const std::vector<double>& areas, double total, double side, double end) {
  struct Side {
    Eigen::Vector3d normal;
    double area;
  };
  std::vector<Side> sides;
  const double twoDegrees = std::cos(2 * 3.14159265358979323846 / 180);
  for (std::size_t t = 0; t < normals.size(); ++t) {
    if (std::abs(normals[t].dot(axis)) >= 0.2) continue;
    const Eigen::Vector3d across = (normals[t] - normals[t].dot(axis) * axis).normalized();
    auto same = std::find_if(sides.begin(), sides.end(), [&](const Side& f) { return f.normal.dot(across) > twoDegrees; });
    if (same == sides.end()) sides.push_back({across, areas[t]});
    else same->area += areas[t];
    if (sides.size() > 64) return false;  // a meshed curve
  }
  std::erase_if(sides, [&](const Side& f) { return f.area < 0.05 * side; });
  std::vector<Eigen::Vector3d> lines;  // the sides' directions up to sign
  for (const Side& f : sides)
    if (std::none_of(lines.begin(), lines.end(), [&](const Eigen::Vector3d& l) { return std::abs(l.dot(f.normal)) > twoDegrees; }))
      lines.push_back(f.normal);
  const double fortyDegrees = std::cos(40 * 3.14159265358979323846 / 180);
  if (lines.size() < 2 || lines.size() > 4) return false;
  for (std::size_t a = 0; a < lines.size(); ++a)
    for (std::size_t b = a + 1; b < lines.size(); ++b)
      if (std::abs(lines[a].dot(lines[b])) > fortyDegrees) return false;
  c.kind = Contact::Prismatic;
  c.axis = axis;
  c.evidence = "the touching faces are " + std::to_string(sides.size()) + " flat sides around one axis, facing " +
               std::to_string(lines.size()) + " directions (" + fixedText(100 * side / total, 0) +
               "% of their area: a square or keyed fit, or a panel in a groove)" +
               (end > 0 ? ", with a shoulder face across it" : "");
  return true;
}

void classify(Contact& c, const std::vector<Eigen::Vector3d>& normals, const std::vector<double>& areas,
              const std::vector<Eigen::Vector3d>& centres) {
  double total = 0;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < normals.size(); ++k) {
    scatter += areas[k] * normals[k] * normals[k].transpose();
    total += areas[k];
  }
  c.area = total;
  if (total <= 0) {
    c.kind = Contact::Other;
    c.evidence = "the surfaces come within the tolerance only at edges or corners";
    return;
  }
  scatter /= total;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);  // eigenvalues ascending
  const Eigen::Vector3d lambda = eig.eigenvalues();
  if (lambda[2] > 0.95) {
    c.kind = Contact::Planar;
    c.axis = eig.eigenvectors().col(2).normalized();
    c.evidence = "the touching faces share one normal (" + fixedText(100 * lambda[2], 0) + "% of their area)";
    return;
  }
  // A cylinder: normals across one axis, perhaps with a shoulder face along it.
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = eig.eigenvectors().col(k).normalized();
    double side = 0, end = 0;
    for (std::size_t t = 0; t < normals.size(); ++t) {
      const double along = std::abs(normals[t].dot(axis));
      if (along < 0.2) side += areas[t];
      else if (along > 0.95) end += areas[t];
    }
    if (side / total < 0.3 || (side + end) / total < 0.9) continue;
    if (prismatic(c, axis, normals, areas, total, side, end)) return;
    // The circle through the side faces' centres, in the plane across the axis (Kasa's fit).
    const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t t = 0; t < normals.size(); ++t) {
      if (std::abs(normals[t].dot(axis)) >= 0.2) continue;
      const double x = centres[t].dot(u), y = centres[t].dot(w);
      const Eigen::Vector3d row(x, y, 1);
      A += areas[t] * row * row.transpose();
      rhs += areas[t] * row * -(x * x + y * y);
    }
    const Eigen::Vector3d s = A.ldlt().solve(rhs);  // x^2 + y^2 + D x + E y + F = 0
    const double cx = -s[0] / 2, cy = -s[1] / 2, r2 = cx * cx + cy * cy - s[2];
    if (!std::isfinite(r2) || r2 <= 0) continue;
    double meanAlong = 0;
    for (const auto& p : centres) meanAlong += p.dot(axis);
    meanAlong /= static_cast<double>(centres.size());
    c.kind = Contact::Cylindrical;
    c.axis = axis;
    c.point = cx * u + cy * w + meanAlong * axis;
    c.radius = std::sqrt(r2);
    c.evidence = "the touching faces turn about one axis (" + fixedText(100 * side / total, 0) + "% of their area; radius " +
                 fixedText(c.radius) + ")" + (end > 0 ? ", with a shoulder face across it" : "");
    return;
  }
  c.kind = Contact::Other;
  c.evidence = "the touching faces are neither one plane nor one cylinder (normal spread " + fixedText(lambda[0], 2) + ", " +
               fixedText(lambda[1], 2) + ", " + fixedText(lambda[2], 2) + ")";
}

}  // namespace

const char* contactKindName(Contact::Kind k) {
  switch (k) {
    case Contact::Planar: return "planar";
    case Contact::Cylindrical: return "cylindrical";
    case Contact::Prismatic: return "prismatic";
    case Contact::Overlap: return "overlap";
    case Contact::Other: return "other";
  }
  return "other";
}

std::vector<Contact> detectContacts(const std::vector<TriangleMesh>& meshes, double tol) {
  const int n = static_cast<int>(meshes.size());
  // OBB-RSS trees answer both collision and distance queries.
  std::vector<std::shared_ptr<const CollisionModel>> models(static_cast<std::size_t>(n));
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const auto& m : meshes) boxes.push_back(m.bounds());
  const CollisionQueries& queries = collisionQueries();
  auto model = [&](int i) -> const CollisionModel& {
    auto& m = models[static_cast<std::size_t>(i)];
    const TriangleMesh& mesh = meshes[static_cast<std::size_t>(i)];
    if (!m) m = queries.model(mesh.vertices, mesh.triangles, BoundingVolume::ObbRss);
    return *m;
  };
  std::vector<Contact> out;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      Eigen::AlignedBox3d near = boxes[static_cast<std::size_t>(i)];
      near.min().array() -= tol;
      near.max().array() += tol;
      if (!near.intersects(boxes[static_cast<std::size_t>(j)])) continue;
      Contact c;
      c.a = i, c.b = j;
      const bool overlapping = queries.collide(model(i), Eigen::Isometry3d::Identity(), model(j),
                                                Eigen::Isometry3d::Identity(), {}, nullptr);
      if (!overlapping) {
        c.distance = queries.distance(model(i), model(j));
        if (c.distance > tol) continue;
      }
      // Where they touch: the triangles of each near the other.
      Eigen::AlignedBox3d common = near.intersection(boxes[static_cast<std::size_t>(j)]);
      common.min().array() -= tol;
      common.max().array() += tol;
      std::vector<Eigen::Vector3d> normals, centres;
      std::vector<double> areas;
      touching(meshes[static_cast<std::size_t>(i)], common, model(j), tol, normals, areas, centres);
      touching(meshes[static_cast<std::size_t>(j)], common, model(i), tol, normals, areas, centres);
      classify(c, normals, areas, centres);
      c.area /= 2;  // both sides were counted
      if (overlapping && c.kind == Contact::Other) {
        c.kind = Contact::Overlap;
        c.evidence = "the meshes interpenetrate: a press fit, or parts modelled overlapping";
      } else if (overlapping) {
        c.evidence += "; the meshes also interpenetrate somewhere";
      }
      out.push_back(c);
    }
  return out;
}

}  // namespace asmplan
