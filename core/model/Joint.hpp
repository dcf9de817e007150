// How two joined parts may still move relative to each other (concepts §1).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace asmplan {

enum class JointType { Rigid, Cylindrical, Revolute, Prismatic, Spherical, Planar };

struct Joint {
  JointType type = JointType::Rigid;
  // Unit axis (cylindrical, revolute, prismatic) or plane normal (planar).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  // A point on the axis (cylindrical, revolute) or the centre (spherical).
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

std::string_view jointTypeName(JointType t);
std::optional<JointType> parseJointType(std::string_view name);
// Relative degrees of freedom that the joint leaves (rigid 0 ... planar 3).
int jointFreedom(JointType t);
// Whether the joint has an axis or normal, and a point, in the product format.
bool jointHasAxis(JointType t);
bool jointHasPoint(JointType t);

}  // namespace asmplan
