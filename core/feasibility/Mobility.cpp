#include "core/feasibility/Mobility.hpp"

#include <numeric>

#include <Eigen/Dense>

namespace asmplan {

namespace {

using Twist = Eigen::Matrix<double, 6, 1>;  // (v at the origin, omega)

Twist rotationAbout(const Eigen::Vector3d& axis, const Eigen::Vector3d& point) {
  Twist t;
  t << point.cross(axis), axis;
  return t;
}
Twist translationAlong(const Eigen::Vector3d& dir) {
  Twist t;
  t << dir, Eigen::Vector3d::Zero();
  return t;
}

// A basis of the relative twists that the joint allows, as columns.
Eigen::MatrixXd allowedTwists(const Joint& j, double scale) {
  const Eigen::Vector3d p = j.point / scale;
  std::vector<Twist> cols;
  switch (j.type) {
    case JointType::Rigid: break;
    case JointType::Revolute: cols.push_back(rotationAbout(j.axis, p)); break;
    case JointType::Prismatic: cols.push_back(translationAlong(j.axis)); break;
    case JointType::Cylindrical:
      cols.push_back(rotationAbout(j.axis, p));
      cols.push_back(translationAlong(j.axis));
      break;
    case JointType::Spherical:
      for (int k = 0; k < 3; ++k) cols.push_back(rotationAbout(Eigen::Vector3d::Unit(k), p));
      break;
    case JointType::Planar: {
      const Eigen::Vector3d u = j.axis.unitOrthogonal();
      cols.push_back(translationAlong(u));
      cols.push_back(translationAlong(j.axis.cross(u)));
      cols.push_back(rotationAbout(j.axis, Eigen::Vector3d::Zero()));
      break;
    }
  }
  Eigen::MatrixXd m(6, cols.size());
  for (std::size_t k = 0; k < cols.size(); ++k) m.col(k) = cols[k];
  return m;
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

int internalDof(const Product& p, const PartSet& s) {
  // Parts joined rigidly move as one body: contract them first, which keeps
  // the matrix small for real products with many rigid fasteners.
  std::vector<int> parent(p.partCount());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<const Liaison*> loose;
  for (const auto& l : p.liaisons) {
    if (!s.test(l.a) || !s.test(l.b)) continue;
    if (l.joint.type == JointType::Rigid) parent[findRoot(parent, l.a)] = findRoot(parent, l.b);
    else loose.push_back(&l);
  }
  if (loose.empty()) return 0;
  std::vector<int> body(p.partCount(), -1);
  int bodies = 0;
  s.forEach([&](int i) {
    const int r = findRoot(parent, i);
    if (body[r] < 0) body[r] = bodies++;
    body[i] = body[r];
  });
  // Conditioning: points in units of the joints' extent, so that rotation
  // and translation columns have comparable norms.
  double scale = 1.0;
  for (const Liaison* l : loose) scale = std::max(scale, l->joint.point.cwiseAbs().maxCoeff());

  std::vector<Eigen::MatrixXd> blocks;
  int rows = 0;
  for (const Liaison* l : loose) {
    const int a = body[l->a], b = body[l->b];
    if (a == b) continue;  // both ends already rigid together: adds no freedom
    const Eigen::MatrixXd u = allowedTwists(l->joint, scale);
    // Projector onto the complement of the allowed twists: P x = 0 iff x allowed.
    Eigen::MatrixXd proj = Eigen::MatrixXd::Identity(6, 6);
    if (u.cols() > 0) {
      const Eigen::MatrixXd q = u.householderQr().householderQ() * Eigen::MatrixXd::Identity(6, u.cols());
      proj -= q * q.transpose();
    }
    Eigen::MatrixXd block = Eigen::MatrixXd::Zero(6, 6 * bodies);
    block.block(0, 6 * a, 6, 6) = -proj;
    block.block(0, 6 * b, 6, 6) = proj;
    blocks.push_back(std::move(block));
    rows += 6;
  }
  if (rows == 0) return 0;
  Eigen::MatrixXd m(rows, 6 * bodies);
  for (std::size_t k = 0; k < blocks.size(); ++k) m.block(6 * k, 0, 6, 6 * bodies) = blocks[k];
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
  qr.setThreshold(1e-9);
  const int nullity = 6 * bodies - static_cast<int>(qr.rank());
  return nullity - 6;
}

}  // namespace asmplan
