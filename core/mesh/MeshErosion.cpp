#include "core/mesh/MeshErosion.hpp"

#include <Eigen/SVD>
#include <vector>

namespace asmplan {

namespace {

double signedVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return v / 6.0;
}

}  // namespace

TriangleMesh erode(const TriangleMesh& in, double delta) {
  TriangleMesh m = in;
  if (delta <= 0) return m;
  const double orientation = signedVolume(in) < 0 ? -1.0 : 1.0;
  std::vector<std::vector<Eigen::Vector3d>> normals(m.vertices.size());
  for (const auto& t : in.triangles) {
    Eigen::Vector3d n = (in.vertices[t[1]] - in.vertices[t[0]]).cross(in.vertices[t[2]] - in.vertices[t[0]]);
    const double len = n.norm();
    if (!(len > 1e-300)) continue;
    n *= orientation / len;
    for (int k = 0; k < 3; ++k) normals[t[k]].push_back(n);
  }
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    const auto& ns = normals[v];
    if (ns.empty()) continue;
    // Least-squares offset o with n_k . o = delta for every adjacent face.
    Eigen::MatrixXd a(ns.size(), 3);
    for (std::size_t k = 0; k < ns.size(); ++k) a.row(k) = ns[k].transpose();
    Eigen::VectorXd b = Eigen::VectorXd::Constant(ns.size(), delta);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(1e-3);
    Eigen::Vector3d o = svd.solve(b);
    const double len = o.norm();
    if (len > 3 * delta) o *= 3 * delta / len;  // sharp spikes: cap the move
    m.vertices[v] -= o;
  }
  return m;
}

}  // namespace asmplan
