// Solids of revolution about the z axis, for the example meshes and tests.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

#include "core/mesh/Mesh.hpp"

namespace asmplan::generators {

// Revolves a closed counter-clockwise (r, z) profile about the z axis in
// `segments` steps. Profile points with r == 0 become single pole vertices;
// profile edges along the axis make no faces. The result is closed, with
// outward normals.
inline TriangleMesh lathe(const std::vector<std::pair<double, double>>& profile, int segments) {
  TriangleMesh m;
  const double pi = std::acos(-1.0);
  std::vector<std::uint32_t> first(profile.size());
  for (std::size_t i = 0; i < profile.size(); ++i) {
    first[i] = static_cast<std::uint32_t>(m.vertices.size());
    const auto [r, z] = profile[i];
    if (r == 0.0) {
      m.vertices.emplace_back(0.0, 0.0, z);
    } else {
      for (int k = 0; k < segments; ++k) {
        const double a = 2.0 * pi * k / segments;
        m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
      }
    }
  }
  auto at = [&](std::size_t i, int k) {
    return profile[i].first == 0.0 ? first[i] : first[i] + static_cast<std::uint32_t>(k % segments);
  };
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const std::size_t j = (i + 1) % profile.size();
    if (profile[i].first == 0.0 && profile[j].first == 0.0) continue;
    for (int k = 0; k < segments; ++k) {
      const auto p0 = at(i, k), p1 = at(i, k + 1), q0 = at(j, k), q1 = at(j, k + 1);
      // The outward side of a counter-clockwise profile edge is its right.
      if (q0 != q1) m.triangles.push_back({p0, q1, q0});
      if (p0 != p1) m.triangles.push_back({p0, p1, q1});
    }
  }
  return m;
}

}  // namespace asmplan::generators
