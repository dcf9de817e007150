// The command modules' mesh reader through assimp: the assimp module
// (app/CommandModules.hpp), opened beside this module at the first mesh file
// the core does not read itself, so that a command on plain OBJ meshes, and
// `--help`, never load assimp. Linked into each command module as an object
// of its own, this definition of assimpReader() is the one the module uses,
// and the core's (core/mesh/AssimpReader.cpp) is left out of it.
#include "app/CommandModules.hpp"
#include "app/ModuleBeside.hpp"
#include "core/mesh/AssimpReader.hpp"

namespace asmplan {

const MeshFileReader& assimpReader() {
  using Entry = const MeshFileReader* (*)();
  // Once, whichever thread asks first.
  static const MeshFileReader* const reader = reinterpret_cast<Entry>(
      app::moduleEntry(app::kAssimpModule, app::kAssimpEntry, "to read meshes through assimp"))();
  return *reader;
}

}  // namespace asmplan
