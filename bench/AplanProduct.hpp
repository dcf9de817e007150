// A real assembly of ../shared/data/aplan as a product, for benchmarks.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/support/JsonReader.hpp"
#include "core/mesh/MeshLoader.hpp"
#include "core/model/Product.hpp"

namespace asmplan::bench {

// A real assembly of ../shared/data/aplan as a product. The data has no
// liaisons yet (their detection from contacts is a later issue): here any two
// parts whose bounding boxes come within 0.2 mm are taken to be in contact,
// which over-approximates the liaison graph but gives real geometry,
// blocking and thumbnails.
inline Product aplanProduct(const std::filesystem::path& dir) {
  const auto doc = parseJsonFile((dir / "manifest.json").string());
  Product p;
  p.name = dir.filename().string();
  p.sourceFile = (dir / "manifest.json").string();
  p.operations = {{"place", 1, 1}};
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const auto& part : doc.at("parts")) {
    Part q;
    q.name = part.at("name").get<std::string>();
    q.meshPath = (dir / part.at("mesh").get<std::string>()).string();
    q.mesh = std::make_shared<const TriangleMesh>(loadMesh(q.meshPath));
    boxes.push_back(q.mesh->bounds());
    p.parts.push_back(std::move(q));
  }
  for (int i = 0; i < p.partCount(); ++i)
    for (int j = i + 1; j < p.partCount(); ++j) {
      Eigen::AlignedBox3d a = boxes[static_cast<std::size_t>(i)];
      a.min().array() -= 0.2;
      a.max().array() += 0.2;
      if (a.intersects(boxes[static_cast<std::size_t>(j)])) {
        Liaison l;
        l.a = i;
        l.b = j;
        p.liaisons.push_back(l);
      }
    }
  return p;
}


}  // namespace asmplan::bench
