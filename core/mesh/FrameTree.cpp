#include "core/mesh/FrameTree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/mesh/TrianglesMeet.hpp"

namespace asmplan {

namespace {

// Triangles a leaf holds at most: a few triangle tests cost less than the
// boxes it would take to tell them apart.
constexpr std::uint32_t kLeafTriangles = 4;

// How much larger than its triangles a box is, as a share of the largest
// coordinate of the tree: far above the rounding of the frame's coordinates
// and of the triangle test, far below any gap the blocking relation tells
// apart (the contact tolerance).
constexpr double kMarginShare = 1e-9;

}  // namespace

Eigen::Matrix3d frameAlong(const Eigen::Vector3d& d) {
  int across = 0;
  d.cwiseAbs().minCoeff(&across);
  const Eigen::Vector3d u = (Eigen::Vector3d::Unit(across) - d * d[across]).normalized();
  Eigen::Matrix3d f;
  f.col(0) = d;
  f.col(1) = u;
  f.col(2) = d.cross(u);
  return f;
}

bool isAxisFrame(const Eigen::Matrix3d& frame) {
  for (int c = 0; c < 3; ++c) {
    int ones = 0;
    for (int r = 0; r < 3; ++r) {
      const double a = std::abs(frame(r, c));
      if (a == 1) ++ones;
      else if (a != 0) return false;
    }
    if (ones != 1) return false;
  }
  return true;
}

FrameTree::FrameTree(std::vector<Triangle> triangles, const Eigen::Matrix3d& frame) : triangles_(std::move(triangles)) {
  build(frame);
}

FrameTree::FrameTree(const std::vector<Eigen::Vector3d>& vertices,
                     const std::vector<std::array<std::uint32_t, 3>>& triangles, const Eigen::Matrix3d& frame) {
  triangles_.reserve(triangles.size());
  for (const auto& t : triangles) triangles_.push_back({vertices[t[0]], vertices[t[1]], vertices[t[2]]});
  build(frame);
}

void FrameTree::build(const Eigen::Matrix3d& frame) {
  const std::size_t n = triangles_.size();
  if (n == 0) return;
  // Each triangle's box in the frame (its centre, twice, is lo + hi).
  struct Item {
    double lo[3], hi[3];
    std::uint32_t index;
  };
  std::vector<Item> items(n);
  const bool axes = isAxisFrame(frame);
  const Eigen::Matrix3d toFrame = frame.transpose();
  double largest = 0;
  for (std::size_t t = 0; t < n; ++t) {
    Item& it = items[t];
    it.index = static_cast<std::uint32_t>(t);
    for (int a = 0; a < 3; ++a) it.lo[a] = std::numeric_limits<double>::infinity(), it.hi[a] = -it.lo[a];
    for (const Eigen::Vector3d& v : triangles_[t]) {
      const Eigen::Vector3d p = axes ? v : Eigen::Vector3d(toFrame * v);
      for (int a = 0; a < 3; ++a) {
        it.lo[a] = std::min(it.lo[a], p[a]);
        it.hi[a] = std::max(it.hi[a], p[a]);
        largest = std::max(largest, std::abs(p[a]));
      }
    }
  }
  // The boxes of an axis frame are the coordinate boxes, in some order of
  // the axes: any order prunes the same pairs, so the identity's is used.
  const double margin = kMarginShare * largest + std::numeric_limits<double>::min();
  nodes_.reserve(2 * (n / kLeafTriangles + 1));
  nodes_.push_back({});
  // (node, first item, end): nodes still to fill.
  std::vector<std::array<std::size_t, 3>> todo{{0, 0, n}};
  while (!todo.empty()) {
    const auto [slot, begin, end] = todo.back();
    todo.pop_back();
    Node node{};
    double centreLo[3], centreHi[3];
    for (int a = 0; a < 3; ++a) {
      node.lo[a] = centreLo[a] = std::numeric_limits<double>::infinity();
      node.hi[a] = centreHi[a] = -node.lo[a];
    }
    for (std::size_t k = begin; k < end; ++k)
      for (int a = 0; a < 3; ++a) {
        node.lo[a] = std::min(node.lo[a], items[k].lo[a]);
        node.hi[a] = std::max(node.hi[a], items[k].hi[a]);
        const double c = items[k].lo[a] + items[k].hi[a];
        centreLo[a] = std::min(centreLo[a], c);
        centreHi[a] = std::max(centreHi[a], c);
      }
    for (int a = 0; a < 3; ++a) node.lo[a] -= margin, node.hi[a] += margin;
    if (end - begin <= kLeafTriangles) {
      node.first = static_cast<std::uint32_t>(begin);
      node.count = static_cast<std::uint32_t>(end - begin);
      nodes_[slot] = node;
      continue;
    }
    // Split at the middle of the centres along the axis where they spread
    // most (one pass); half and half by position when they all coincide.
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (centreHi[a] - centreLo[a] > centreHi[axis] - centreLo[axis]) axis = a;
    const double cut = (centreLo[axis] + centreHi[axis]) / 2;
    auto first = items.begin() + static_cast<std::ptrdiff_t>(begin), last = items.begin() + static_cast<std::ptrdiff_t>(end);
    std::size_t mid = begin + static_cast<std::size_t>(std::partition(first, last, [axis, cut](const Item& x) {
                                                          return x.lo[axis] + x.hi[axis] < cut;
                                                        }) - first);
    if (mid == begin || mid == end) mid = begin + (end - begin) / 2;
    node.first = static_cast<std::uint32_t>(nodes_.size());
    node.count = 0;
    nodes_[slot] = node;
    nodes_.push_back({});
    nodes_.push_back({});
    todo.push_back({node.first, begin, mid});
    todo.push_back({node.first + 1, mid, end});
  }
  std::vector<Triangle> ordered;
  ordered.reserve(n);
  for (const Item& it : items) ordered.push_back(triangles_[it.index]);
  triangles_ = std::move(ordered);
}

bool FrameTree::meets(const FrameTree& other) const {
  if (empty() || other.empty()) return false;
  auto apart = [](const Node& a, const Node& b) {
    for (int k = 0; k < 3; ++k)
      if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return true;
    return false;
  };
  auto size = [](const Node& a) { return std::max({a.hi[0] - a.lo[0], a.hi[1] - a.lo[1], a.hi[2] - a.lo[2]}); };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const Node& a = nodes_[i];
    const Node& b = other.nodes_[j];
    if (apart(a, b)) continue;
    if (a.count && b.count) {
      for (std::uint32_t p = a.first; p < a.first + a.count; ++p) {
        const Triangle& s = triangles_[p];
        for (std::uint32_t q = b.first; q < b.first + b.count; ++q) {
          const Triangle& t = other.triangles_[q];
          if (trianglesMeet(s[0], s[1], s[2], t[0], t[1], t[2])) return true;
        }
      }
      continue;
    }
    if (!b.count && (a.count || size(b) > size(a))) {
      stack.push_back({i, b.first + 1});
      stack.push_back({i, b.first});
    } else {
      stack.push_back({a.first + 1, j});
      stack.push_back({a.first, j});
    }
  }
  return false;
}

}  // namespace asmplan
