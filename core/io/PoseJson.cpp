#include "core/io/PoseJson.hpp"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

namespace asmplan {

namespace {

Eigen::Matrix3d parseRotationMatrix(const JsonReader& r) {
  if (r.arraySize() != 3) r.fail("a rotation matrix is 3 rows of 3 numbers");
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    const auto row = r.at(i);
    if (row.arraySize() != 3) row.fail("a rotation matrix row has 3 numbers");
    for (int j = 0; j < 3; ++j) m(i, j) = row.at(j).number();
  }
  const double orth = (m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-6) r.fail("not a rotation: the rows are not orthonormal (R^T R differs from I by " +
                          std::to_string(orth) + ")");
  if (m.determinant() < 0) r.fail("not a rotation: the determinant is -1 (a reflection)");
  return m;
}

Eigen::Matrix3d parseQuaternion(const JsonReader& r) {
  if (r.arraySize() != 4) r.fail("a quaternion is [x, y, z, w]");
  const Eigen::Quaterniond q(r.at(3).number(), r.at(0).number(), r.at(1).number(), r.at(2).number());
  if (std::abs(q.norm() - 1.0) > 1e-6)
    r.fail("not a rotation: the quaternion's norm is " + std::to_string(q.norm()) + ", not 1");
  return q.normalized().toRotationMatrix();
}

}  // namespace

Eigen::Isometry3d parsePose(const JsonReader& r) {
  r.onlyKeys({"translation", "rotation", "quaternion"});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (auto t = r.optionalField("translation")) pose.translation() = Eigen::Vector3d(t->vec3()[0], t->vec3()[1], t->vec3()[2]);
  auto rot = r.optionalField("rotation");
  auto quat = r.optionalField("quaternion");
  if (rot && quat) quat->fail("give either \"rotation\" or \"quaternion\", not both");
  if (rot) pose.linear() = parseRotationMatrix(*rot);
  if (quat) pose.linear() = parseQuaternion(*quat);
  return pose;
}

namespace {

double rounded(double v) {
  const double r = std::round(v * 1e9) / 1e9;
  return r == 0 ? 0.0 : r;
}

}  // namespace

nlohmann::ordered_json roundedVector(const Eigen::Vector3d& v) {
  return nlohmann::ordered_json::array({rounded(v.x()), rounded(v.y()), rounded(v.z())});
}

nlohmann::ordered_json poseJson(const Eigen::Isometry3d& pose) {
  nlohmann::ordered_json j;
  j["translation"] = roundedVector(pose.translation());
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(roundedVector(pose.linear().row(i).transpose()));
  j["rotation"] = rows;
  return j;
}

}  // namespace asmplan
