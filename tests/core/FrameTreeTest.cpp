// FrameTree (core/mesh/FrameTree): whether two triangle sets meet, against
// every pair of triangles tested one by one, and against FCL's own trees on
// the parts of the simple product, in the world's axes and in tilted frames.
#include <random>

#include <gtest/gtest.h>

#include "core/mesh/CollisionQueries.hpp"
#include "core/mesh/FrameTree.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/mesh/SilhouetteSweep.hpp"
#include "core/mesh/TrianglesMeet.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

using Triangles = std::vector<FrameTree::Triangle>;

bool anyPairMeets(const Triangles& a, const Triangles& b) {
  for (const auto& s : a)
    for (const auto& t : b)
      if (trianglesMeet(s[0], s[1], s[2], t[0], t[1], t[2])) return true;
  return false;
}

// Small triangles scattered in a box, a few of them long and thin (as the
// quads of a sweep are).
Triangles scattered(std::mt19937& rng, int count, const Eigen::Vector3d& offset) {
  std::uniform_real_distribution<double> at(0, 10), side(-1, 1), stretch(0, 1);
  Triangles out;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d c(at(rng), at(rng), at(rng));
    FrameTree::Triangle t;
    for (auto& v : t) v = offset + c + Eigen::Vector3d(side(rng), side(rng), side(rng)) * 1.5;
    if (stretch(rng) < 0.2) t[2] += Eigen::Vector3d(side(rng), side(rng), side(rng)) * 8;
    out.push_back(t);
  }
  return out;
}

std::vector<Eigen::Matrix3d> frames() {
  std::vector<Eigen::Matrix3d> out{Eigen::Matrix3d::Identity(), frameAlong(Eigen::Vector3d(0, 0, -1)),
                                   frameAlong(Eigen::Vector3d(0, 1, 0))};
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0.3, -0.5, 0.8), Eigen::Vector3d(-1, 2, 3)})
    out.push_back(frameAlong(d.normalized()));
  return out;
}

TEST(FrameTree, FramesAlongADirection) {
  for (const Eigen::Matrix3d& f : frames()) {
    EXPECT_NEAR((f.transpose() * f - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
    EXPECT_GT(f.determinant(), 0);
  }
  EXPECT_TRUE(isAxisFrame(frameAlong(Eigen::Vector3d(0, 0, -1))));
  EXPECT_TRUE(isAxisFrame(frameAlong(Eigen::Vector3d(1, 0, 0))));
  EXPECT_FALSE(isAxisFrame(frameAlong(Eigen::Vector3d(1, 1, 0).normalized())));
}

TEST(FrameTree, MeetsExactlyWhenSomePairOfTrianglesMeets) {
  std::mt19937 rng(7);
  int meeting = 0, apart = 0;
  for (int round = 0; round < 60; ++round) {
    const int na = 1 + static_cast<int>(rng() % 60), nb = 1 + static_cast<int>(rng() % 60);
    // Offsets from overlapping to well apart, so that both answers occur.
    const Eigen::Vector3d offset(static_cast<double>(round % 6) * 2.5, 0, 0);
    const Triangles a = scattered(rng, na, Eigen::Vector3d::Zero()), b = scattered(rng, nb, offset);
    const bool expected = anyPairMeets(a, b);
    (expected ? meeting : apart)++;
    for (const Eigen::Matrix3d& f : frames()) {
      const FrameTree ta(a, f), tb(b, f);
      EXPECT_EQ(ta.meets(tb), expected) << "round " << round;
      EXPECT_EQ(tb.meets(ta), expected) << "round " << round;
    }
  }
  EXPECT_GT(meeting, 10);
  EXPECT_GT(apart, 10);
  EXPECT_FALSE(FrameTree().meets(FrameTree(scattered(rng, 3, Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity())));
}

// Each part of the simple product swept along a direction, against each
// other part: the same answers as FCL's trees of the same triangles.
TEST(FrameTree, SweepsOfTheSimpleProductMeetAsWithFcl) {
  const Product p = loadProduct(test::simpleProductDir().string());
  const double length = 1000;
  int blocked = 0, free = 0;
  for (const Eigen::Vector3d& raw : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0),
                                     Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(0.2, -0.3, 1)}) {
    const Eigen::Vector3d d = raw.normalized();
    const Eigen::Matrix3d f = frameAlong(d);
    for (std::size_t i = 0; i < p.parts.size(); ++i) {
      const TriangleMesh mi = p.parts[i].mesh->transformed(p.parts[i].pose);
      const EdgeTable table = edgeTable(mi);
      const FrameTree sweep(silhouetteSweepTriangles(mi, table, d, length), f);
      const auto fclSweep = silhouetteSweep(mi, table, d, length);
      for (std::size_t j = 0; j < p.parts.size(); ++j) {
        if (j == i) continue;
        const TriangleMesh mj = p.parts[j].mesh->transformed(p.parts[j].pose);
        const bool expected = collides(fclSweep, collisionQueries().model(mj.vertices, mj.triangles, BoundingVolume::Obb));
        EXPECT_EQ(sweep.meets(FrameTree(mj.vertices, mj.triangles, f)), expected)
            << p.parts[i].name << " along " << d.transpose() << " against " << p.parts[j].name;
        (expected ? blocked : free)++;
      }
    }
  }
  EXPECT_GT(blocked, 5);
  EXPECT_GT(free, 5);
}

// The toy truck of ../shared/data (its chassis swept along +z against a cabin
// door): a silhouette edge along the motion sweeps a flat triangle, a
// segment, which FCL's triangle test took for meeting a triangle of the same
// plane 68 mm away; FCL's trees then said the chassis was blocked. The sweep
// leaves such triangles out, and the boxes keep the two apart.
TEST(FrameTree, AFlatTriangleDoesNotMeetAFarTriangleOfItsPlane) {
  const FrameTree::Triangle segment{Eigen::Vector3d(39.95, -85.05, 0.05), Eigen::Vector3d(39.95, -85.05, 9.95),
                                    Eigen::Vector3d(39.95, -85.05, 519.2)};
  const FrameTree::Triangle far{Eigen::Vector3d(39.95, -17.3, 15.78), Eigen::Vector3d(39.95, -16.47, 14.14),
                                Eigen::Vector3d(39.95, -8.76, 15.31)};
  EXPECT_TRUE(anyPairMeets({segment}, {far}));  // FCL's test alone
  EXPECT_FALSE(FrameTree({segment}, Eigen::Matrix3d::Identity()).meets(FrameTree({far}, Eigen::Matrix3d::Identity())));
  // A box swept up: its four vertical edges are along the motion; its eight
  // rims and the diagonals of its four sides (edges of faces seen edgewise)
  // sweep two triangles each.
  TriangleMesh box;
  box.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  box.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                   {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  const auto sweep = silhouetteSweepTriangles(box, edgeTable(box), Eigen::Vector3d::UnitZ(), 10);
  EXPECT_EQ(sweep.size(), 24u);
  for (const auto& t : sweep) EXPECT_GT((t[1] - t[0]).cross(t[2] - t[0]).squaredNorm(), 0);
}

}  // namespace
}  // namespace asmplan
