#include "core/mesh/AssimpReader.hpp"

#include <algorithm>
#include <filesystem>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/mesh/MeshLimitChecks.hpp"
#include "core/support/InputError.hpp"

namespace asmplan {

namespace {

void checkTriangles(const std::string& path, const aiScene* scene, const MeshLimits& limits) {
  std::size_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  checkTriangleCount(path, faces, limits);
}

// Why assimp gave no scene, in our words where we know its wording: a file
// whose only primitives are points or lines ends with no mesh at all.
InputError readError(const std::string& path, const Assimp::Importer& importer) {
  const std::string why = importer.GetErrorString();
  for (const char* empty : {"No meshes remaining", "contains no faces", "mNumMeshes is 0"})
    if (why.find(empty) != std::string::npos)
      return InputError(path, "", "the mesh has no triangles (only points or lines, or nothing)");
  const std::size_t end = why.find_last_not_of(" \t\r\n");
  return InputError(path, "", "cannot read the mesh: " + why.substr(0, end == std::string::npos ? 0 : end + 1));
}

class AssimpMeshReader final : public MeshFileReader {
 public:
  TriangleMesh mesh(const std::string& path, const MeshLimits& limits) const override;
  std::vector<std::pair<std::string, TriangleMesh>> parts(const std::string& path,
                                                          const MeshLimits& limits) const override;
};

TriangleMesh AssimpMeshReader::mesh(const std::string& path, const MeshLimits& limits) const {
  Assimp::Importer importer;
  // Points and lines are dropped; node transforms are applied so that a
  // multi-mesh file arrives in its own frame.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                aiProcess_PreTransformVertices);
  if (!scene) throw readError(path, importer);
  checkTriangles(path, scene, limits);

  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      checkVertexCoordinates(path, "", v, p.x, p.y, p.z, limits);
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  out = weldVertices(out);
  if (out.triangles.empty()) throw InputError(path, "", "the mesh has no triangles");
  return out;
}

std::vector<std::pair<std::string, TriangleMesh>> AssimpMeshReader::parts(const std::string& path,
                                                                        const MeshLimits& limits) const {
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) throw readError(path, importer);
  checkTriangles(path, scene, limits);
  const std::string stem = std::filesystem::path(path).stem().string();
  std::vector<std::pair<std::string, TriangleMesh>> parts;
  std::vector<std::string> taken;
  // Depth first, each node's transform composed with its parents'.
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{{scene->mRootNode, scene->mRootNode->mTransformation}};
  while (!stack.empty()) {
    const auto [node, toWorld] = stack.back();
    stack.pop_back();
    for (unsigned c = node->mNumChildren; c-- > 0;)
      stack.push_back({node->mChildren[c], toWorld * node->mChildren[c]->mTransformation});
    TriangleMesh mesh;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* m = scene->mMeshes[node->mMeshes[k]];
      if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
      const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D p = toWorld * m->mVertices[v];
        checkVertexCoordinates(path, std::string(node->mName.C_Str()), v, p.x, p.y, p.z, limits);
        mesh.vertices.emplace_back(p.x, p.y, p.z);
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f)
        if (m->mFaces[f].mNumIndices == 3)
          mesh.triangles.push_back({base + m->mFaces[f].mIndices[0], base + m->mFaces[f].mIndices[1], base + m->mFaces[f].mIndices[2]});
    }
    mesh = weldVertices(mesh);
    if (mesh.triangles.empty()) continue;
    std::string name = node->mName.C_Str();
    if (name.empty() || std::find(taken.begin(), taken.end(), name) != taken.end())
      name = stem + "_" + std::to_string(parts.size() + 1);
    taken.push_back(name);
    parts.emplace_back(name, std::move(mesh));
  }
  if (parts.empty()) throw InputError(path, "", "the file has no triangles");
  return parts;
}

}  // namespace

const MeshFileReader& assimpReader() {
  static const AssimpMeshReader reader;
  return reader;
}

}  // namespace asmplan
