// Which parts touch, and how, from their meshes in the assembled pose: the
// liaisons a product imported from a CAD export needs. Two parts are in
// contact when their surfaces come within the tolerance (FCL distance
// queries on bounding-volume trees); the contact is then classified from
// the normals of the touching triangles:
// - planar: the normals are (anti)parallel: a planar joint, placed;
// - cylindrical: the normals lie in one plane: a cylindrical joint about
//   the plane's normal, through the centre of the best-fitting circle,
//   inserted (a shoulder face across the axis is allowed beside it);
// - prismatic: those normals point in at most four directions, far apart
//   (a square tenon, a key, a panel in a groove): a prismatic joint along
//   the axis, inserted;
// - overlap: the meshes interpenetrate: a press fit (or a modelling overlap);
// - other: anything else (a rigid joint, placed), to be reviewed.
// Every classification is a guess with its evidence, for the user to check.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/Mesh.hpp"

namespace asmplan {

struct Contact {
  enum Kind { Planar, Cylindrical, Prismatic, Overlap, Other };
  int a = 0, b = 0;  // part indices, a < b
  Kind kind = Other;
  double distance = 0;                                 // the closest approach (0: touching or interpenetrating)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     // plane normal, cylinder or prism axis (unit)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();     // on the axis (cylindrical)
  double radius = 0;                                   // of the fitted circle (cylindrical)
  double area = 0;                                     // of the touching triangles of a, about
  std::string evidence;                                // why this kind, in words
};

// Meshes in one global frame; tolerance > 0 in the meshes' unit.
std::vector<Contact> detectContacts(const std::vector<TriangleMesh>& meshes, double tolerance);

const char* contactKindName(Contact::Kind k);

}  // namespace asmplan
