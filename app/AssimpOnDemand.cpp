// The command modules' mesh reader through assimp: the assimp module
// (app/CommandModules.hpp), opened beside this module at the first mesh file
// the core does not read itself, so that a command on plain OBJ meshes, and
// `--help`, never load assimp. Linked into each command module as an object
// of its own, this definition of assimpReader() is the one the module uses,
// and the core's (core/mesh/AssimpReader.cpp) is left out of it.
#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/CommandModules.hpp"
#include "core/mesh/AssimpReader.hpp"

namespace asmplan {

namespace {

const MeshFileReader* openAssimpModule() {
  Dl_info self{};
  if (!dladdr(reinterpret_cast<void*>(&openAssimpModule), &self) || !self.dli_fname)
    throw std::runtime_error("cannot find the folder of asmplan's modules to load " + std::string(app::kAssimpModule));
  const std::string file = (std::filesystem::path(self.dli_fname).parent_path() / app::kAssimpModule).string();
  void* module = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!module) throw std::runtime_error("cannot load " + file + " to read meshes through assimp: " + dlerror());
  using Entry = const MeshFileReader* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(module, app::kAssimpEntry));
  if (!entry) throw std::runtime_error(file + " has no " + app::kAssimpEntry);
  return entry();
}

}  // namespace

const MeshFileReader& assimpReader() {
  static const MeshFileReader* const reader = openAssimpModule();  // once, whichever thread asks first
  return *reader;
}

}  // namespace asmplan
