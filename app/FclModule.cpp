// The FCL module (app/CommandModules.hpp): the core's collision queries
// through FCL, for the two command modules, which link the core without them.
#include "core/mesh/CollisionQueries.hpp"

extern "C" __attribute__((visibility("default"))) const asmplan::CollisionQueries* asmplan_collision_queries() {
  return &asmplan::collisionQueries();
}
