#include "core/mesh/MeshWriter.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <Eigen/Geometry>

namespace asmplan {

void writeStl(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot write the mesh");
  char header[80] = {};
  std::strncpy(header, "asmplan import", sizeof header - 1);
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);  // little-endian on every machine we build for
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() > 0) n.normalize();
    float record[12];
    int k = 0;
    const Eigen::Vector3d* corners[4] = {&n, &a, &b, &c};
    for (const Eigen::Vector3d* v : corners)
      for (int i = 0; i < 3; ++i) record[k++] = static_cast<float>((*v)[i]);
    out.write(reinterpret_cast<const char*>(record), sizeof record);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  if (!out) throw std::runtime_error(path + ": cannot write the mesh");
}

}  // namespace asmplan
