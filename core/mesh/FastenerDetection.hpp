// Which parts of an imported product are fasteners, read from their shape
// and contacts as an engineer reads an assembly drawing:
// - a bolt, screw or pin: long along an axis (1.5 times its width), small
//   beside the parts it holds (half their size; the nuts on it are not
//   compared), and held about that axis by two or more of them: coaxial
//   cylindrical contacts or fits (a shank in a hole, a thread in a nut or
//   a tapped hole) or a head seated on a face across the axis. The holes
//   it only passes through may be clearance holes its shank never touches;
// - a nut: a ring, shorter along its axis than it is wide and at most six
//   times as wide as its bore's radius (not a plate), on a bolt's
//   shank or thread (the contact is on its bore), seated on a face across
//   that axis of a part at least twice its size.
// A fastener's contacts on its shank, thread, head and seat are screwed
// and rigid. A nut's face on the part it clamps is marked a seat
// (Liaison::seat): it holds nothing until the nut is screwed on, so a nut
// under a plate falls until then. (A bolt's head still holds the part it
// rests on, even pointing up.) A side touch (a face along the axis) stays
// a planar contact.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/ContactDetection.hpp"
#include "core/mesh/Mesh.hpp"

namespace asmplan {

struct Fasteners {
  enum Role : char { None, Bolt, Nut };
  std::vector<Role> role;             // per part
  std::vector<Eigen::Vector3d> axis;  // per part: a fastener's axis
  std::vector<int> bolt;              // per part: a nut's bolt (-1 otherwise)

  std::vector<int> parts() const;  // the fasteners, ascending
  // The fastener that contact c makes fast (the bolt when it joins a bolt
  // and its nut), or -1.
  int holding(const Contact& c) const;
  // The fastener whose seat contact c is (a planar contact across its
  // axis: a head or a nut's face), or -1.
  int seated(const Contact& c) const;
  // Why part f (a bolt) holds a contact, in words: "F looks like a
  // fastener (...): screwed, rigid".
  std::string why(int f, const std::vector<std::string>& names) const;
  // What a seat of fastener f (a nut's face, a bolt's head) is, in words:
  // "F looks like a nut (...): its seat, ..." or "F looks like a fastener
  // (...): its head rests here, ...".
  std::string seatNote(int f, const std::vector<std::string>& names) const;
};

// `contacts` as detectContacts gives them, with each fit (a thread or a
// press fit found in an interpenetration) given as a cylindrical contact
// about its axis. Meshes in one global frame; tolerance in their unit.
Fasteners findFasteners(const std::vector<TriangleMesh>& meshes, const std::vector<Contact>& contacts, double tolerance);

}  // namespace asmplan
