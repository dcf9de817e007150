#include "core/support/FileKinds.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace asmplan {

namespace {

constexpr std::array<const char*, 9> kMeshExtensions{".stl", ".obj", ".ply", ".gltf", ".glb", ".off", ".3mf", ".dae", ".fbx"};
constexpr std::array<const char*, 4> kCadExtensions{".step", ".stp", ".iges", ".igs"};

template <std::size_t N>
bool hasExtension(const std::filesystem::path& path, const std::array<const char*, N>& extensions) {
  const std::string ext = lowerExtension(path);
  return std::any_of(extensions.begin(), extensions.end(), [&](const char* e) { return ext == e; });
}

}  // namespace

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool isMeshFileName(const std::filesystem::path& path) { return hasExtension(path, kMeshExtensions); }
bool isCadFileName(const std::filesystem::path& path) { return hasExtension(path, kCadExtensions); }
int meshFormatCount() { return static_cast<int>(kMeshExtensions.size()); }

}  // namespace asmplan
