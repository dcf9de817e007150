#include "core/feasibility/Mobility.hpp"

#include <gtest/gtest.h>

#include "core/model/PartSetSyntax.hpp"
#include "core/io/ProductLoader.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

int dofOf(const Product& p, const std::string& parts) { return internalDof(p, parsePartSet(p, parts, "t", "t")); }

Product chainOf(int parts, const std::vector<Joint>& joints) {
  std::vector<std::pair<std::string, TriangleMesh>> ps;
  for (int i = 0; i < parts; ++i) ps.push_back({"p" + std::to_string(i), test::box({0, 0, 0}, {1, 1, 1})});
  Product p = test::meshProduct(ps);
  for (std::size_t k = 0; k < joints.size(); ++k)
    test::addLiaison(p, "p" + std::to_string(k), "p" + std::to_string(k + 1), joints[k]);
  return p;
}

TEST(Mobility, SimpleProductSubassemblies) {
  const Product p = loadProduct(test::simpleProductDir().string());
  EXPECT_EQ(dofOf(p, "cap"), 0);
  EXPECT_EQ(dofOf(p, "cap+stick"), 3);        // spherical
  EXPECT_EQ(dofOf(p, "stick+receptacle"), 2);  // cylindrical
  EXPECT_EQ(dofOf(p, "cap+receptacle"), 0);    // rigid
  EXPECT_EQ(dofOf(p, "stick+receptacle+handle"), 1);  // turns about its axis
  EXPECT_EQ(dofOf(p, "cap+stick+receptacle"), 1);
  EXPECT_EQ(dofOf(p, "cap+stick+receptacle+handle"), 1);
}

TEST(Mobility, EachJointAlone) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  EXPECT_EQ(dofOf(chainOf(2, {{JointType::Rigid, z, o}}), "p0+p1"), 0);
  EXPECT_EQ(dofOf(chainOf(2, {{JointType::Revolute, z, {5, 0, 0}}}), "p0+p1"), 1);
  EXPECT_EQ(dofOf(chainOf(2, {{JointType::Prismatic, z, o}}), "p0+p1"), 1);
  EXPECT_EQ(dofOf(chainOf(2, {{JointType::Cylindrical, z, {1, 2, 3}}}), "p0+p1"), 2);
  EXPECT_EQ(dofOf(chainOf(2, {{JointType::Spherical, z, {7, 7, 7}}}), "p0+p1"), 3);
  EXPECT_EQ(dofOf(chainOf(2, {{JointType::Planar, Eigen::Vector3d(1, 1, 0).normalized(), o}}), "p0+p1"), 3);
}

TEST(Mobility, SerialChainsAddAndLoopsConstrain) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  // Two revolute joints in series: 2 DOF.
  Product serial = chainOf(3, {{JointType::Revolute, z, {0, 0, 0}}, {JointType::Revolute, z, {10, 0, 0}}});
  EXPECT_EQ(dofOf(serial, "p0+p1+p2"), 2);
  // Closing the loop with a rigid joint between p0 and p2: a four-bar with
  // one link fused is rigid... here two parallel revolutes fused: 0 DOF.
  test::addLiaison(serial, "p0", "p2", {JointType::Rigid, z, o});
  EXPECT_EQ(dofOf(serial, "p0+p1+p2"), 0);
  // Two revolutes about the same axis between the same bodies (through a
  // third part rigid with one end) keep 1 DOF.
  Product same = chainOf(3, {{JointType::Revolute, z, {0, 0, 0}}, {JointType::Rigid, z, o}});
  test::addLiaison(same, "p0", "p2", {JointType::Revolute, z, {0, 0, 5}});
  EXPECT_EQ(dofOf(same, "p0+p1+p2"), 1);
}

}  // namespace
}  // namespace asmplan
