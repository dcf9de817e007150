#include "core/model/Joint.hpp"

#include <array>
#include <utility>

namespace asmplan {

namespace {
constexpr std::array<std::pair<JointType, std::string_view>, 6> kNames{{
    {JointType::Rigid, "rigid"},
    {JointType::Cylindrical, "cylindrical"},
    {JointType::Revolute, "revolute"},
    {JointType::Prismatic, "prismatic"},
    {JointType::Spherical, "spherical"},
    {JointType::Planar, "planar"},
}};
}  // namespace

std::string_view jointTypeName(JointType t) {
  for (auto [k, n] : kNames)
    if (k == t) return n;
  return "rigid";
}

std::optional<JointType> parseJointType(std::string_view name) {
  for (auto [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

int jointFreedom(JointType t) {
  switch (t) {
    case JointType::Rigid: return 0;
    case JointType::Cylindrical: return 2;
    case JointType::Revolute: return 1;
    case JointType::Prismatic: return 1;
    case JointType::Spherical: return 3;
    case JointType::Planar: return 3;
  }
  return 0;
}

bool jointHasAxis(JointType t) {
  return t == JointType::Cylindrical || t == JointType::Revolute || t == JointType::Prismatic ||
         t == JointType::Planar;
}

bool jointHasPoint(JointType t) {
  return t == JointType::Cylindrical || t == JointType::Revolute || t == JointType::Spherical;
}

}  // namespace asmplan
