// The command modules' collision queries through FCL: the FCL module
// (app/CommandModules.hpp), opened beside this module at the first query, so
// that count, plan, blocking and `--help` never load FCL (the blocking
// relation does not use it). Linked into each command module as an object of
// its own, this definition of collisionQueries() is the one the module uses,
// and the core's (core/mesh/FclQueries.cpp) is left out of it.
#include "app/CommandModules.hpp"
#include "app/ModuleBeside.hpp"
#include "core/mesh/CollisionQueries.hpp"

namespace asmplan {

const CollisionQueries& collisionQueries() {
  using Entry = const CollisionQueries* (*)();
  // Once, whichever thread asks first.
  static const CollisionQueries* const queries = reinterpret_cast<Entry>(
      app::moduleEntry(app::kFclModule, app::kFclEntry, "for collision queries through FCL"))();
  return *queries;
}

}  // namespace asmplan
