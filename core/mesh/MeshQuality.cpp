#include "core/mesh/MeshQuality.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace asmplan {

MeshQuality meshQuality(const TriangleMesh& m) {
  MeshQuality q;
  // Each edge once per triangle, keyed by its two vertices in order, with
  // the direction the triangle runs it.
  std::vector<std::pair<std::uint64_t, int>> edges;
  edges.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    q.volume += a.dot(b.cross(c)) / 6;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = t[static_cast<std::size_t>(k)], v = t[static_cast<std::size_t>((k + 1) % 3)];
      edges.push_back({std::uint64_t{std::min(u, v)} << 32 | std::max(u, v), u < v ? 1 : -1});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    int sum = 0;
    for (; j < edges.size() && edges[j].first == edges[i].first; ++j) sum += edges[j].second;
    const std::size_t uses = j - i;
    if (uses == 1) ++q.openEdges;
    else if (uses > 2) ++q.nonManifoldEdges;
    else if (sum != 0) ++q.misorientedEdges;
    i = j;
  }
  return q;
}

std::string orientAndCheck(TriangleMesh& m) {
  const MeshQuality q = meshQuality(m);
  if (q.closed() && q.volume < 0) {
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
    return "it was inside out (its triangles faced inward): turned the right way out";
  }
  std::string what;
  auto add = [&what](std::size_t n, const std::string& text) {
    if (n == 0) return;
    what += (what.empty() ? "" : ", ") + std::to_string(n) + " " + text;
  };
  add(q.openEdges, q.openEdges == 1 ? "edge borders a hole" : "edges border holes");
  add(q.nonManifoldEdges, q.nonManifoldEdges == 1 ? "edge is shared by three triangles or more"
                                                   : "edges are shared by three triangles or more");
  add(q.misorientedEdges, q.misorientedEdges == 1 ? "edge joins triangles facing opposite ways"
                                                   : "edges join triangles facing opposite ways");
  if (what.empty()) return "";
  return "not a closed surface (" + what +
         "): blocking is still tested, but shrinking for fits and telling fasteners need a closed mesh; repair it "
         "in the CAD export";
}

}  // namespace asmplan
