#include "core/mesh/ComponentGaps.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>

#include "core/mesh/CollisionQueries.hpp"

namespace asmplan {

namespace {

double boxDistance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0).norm();
}

}  // namespace

std::vector<ComponentGap> componentGaps(const std::vector<TriangleMesh>& meshes,
                                        const std::vector<std::vector<int>>& components) {
  const std::size_t k = components.size();
  std::vector<int> of(meshes.size(), -1);
  for (std::size_t c = 0; c < k; ++c)
    for (int i : components[c]) of[static_cast<std::size_t>(i)] = static_cast<int>(c);
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const auto& m : meshes) boxes.push_back(m.bounds());
  std::vector<std::shared_ptr<const CollisionModel>> models(meshes.size());
  auto model = [&](int i) -> const CollisionModel& {
    auto& m = models[static_cast<std::size_t>(i)];
    const TriangleMesh& mesh = meshes[static_cast<std::size_t>(i)];
    if (!m) m = collisionQueries().model(mesh.vertices, mesh.triangles, BoundingVolume::ObbRss);
    return *m;
  };
  // Pairs across components, nearest boxes first: a pair whose boxes lie
  // farther apart than the best distance found between its two components
  // cannot beat it.
  struct Candidate {
    double bound;
    int a, b;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < meshes.size(); ++i)
    for (std::size_t j = i + 1; j < meshes.size(); ++j)
      if (of[i] >= 0 && of[j] >= 0 && of[i] != of[j])
        candidates.push_back({boxDistance(boxes[i], boxes[j]), static_cast<int>(i), static_cast<int>(j)});
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return x.bound != y.bound ? x.bound < y.bound : std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b);
  });
  std::map<std::pair<int, int>, ComponentGap> closest;
  for (const Candidate& c : candidates) {
    const auto key = std::minmax(of[static_cast<std::size_t>(c.a)], of[static_cast<std::size_t>(c.b)]);
    auto it = closest.find(key);
    if (it != closest.end() && c.bound >= it->second.distance) continue;
    const double d = std::max(0.0, collisionQueries().distance(model(c.a), model(c.b)));
    if (it == closest.end() || d < it->second.distance) closest[key] = {c.a, c.b, d};
  }
  // The shortest gaps that join every component (Kruskal).
  std::vector<ComponentGap> edges;
  for (const auto& [key, gap] : closest) edges.push_back(gap);
  std::stable_sort(edges.begin(), edges.end(),
                   [](const ComponentGap& x, const ComponentGap& y) { return x.distance < y.distance; });
  std::vector<int> root(k);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[static_cast<std::size_t>(x)] != x) x = root[static_cast<std::size_t>(x)];
    return x;
  };
  std::vector<ComponentGap> out;
  for (const ComponentGap& e : edges) {
    const int ra = find(of[static_cast<std::size_t>(e.a)]), rb = find(of[static_cast<std::size_t>(e.b)]);
    if (ra == rb) continue;
    root[static_cast<std::size_t>(ra)] = rb;
    out.push_back(e);
  }
  return out;
}

}  // namespace asmplan
