// A product from a CAD export: a folder of meshes (one part per file, named
// after the file), a manifest listing them (like those of ../shared/data) or
// one multi-mesh file (a part per node: glTF nodes, OBJ groups),
// in the assembled pose, in one frame. The liaisons come from contacts
// (core/ContactDetection.hpp); each becomes a joint and an operation:
//   planar contact        -> planar joint, "place"
//   cylindrical contact   -> cylindrical joint, "insert"
//   a fastener-like part  -> rigid joints, "screw" (a part long along one axis
//                            whose cylindrical contacts with two or more parts
//                            share that axis)
//   interpenetrating      -> rigid joint, "press"
//   anything else         -> rigid joint, "place"
// Every liaison carries its evidence: they are guesses to review.
#pragma once

#include <string>
#include <vector>

#include "core/ContactDetection.hpp"
#include "core/Product.hpp"

namespace asmplan {

struct ImportOptions {
  std::string name;        // default: the folder's (or the manifest's product) name
  double tolerance = 0;    // 0: 0.1 mm, or 1e-4 of the product's diagonal when that is larger
};

struct ImportedProduct {
  Product product;                     // parts with meshes and liaisons, ready to plan
  std::vector<std::string> meshFiles;  // per part: the source mesh file ("": a part of one multi-mesh file)
  std::vector<Contact> contacts;       // per liaison, in order
  std::vector<std::string> evidence;   // per liaison: the guess, in words
  std::vector<int> fasteners;          // parts taken for fasteners
  std::vector<std::vector<int>> components;  // of the contact graph (one when connected)
};

// Throws InputError naming the file for a missing source, an unreadable
// mesh, a folder without meshes, a malformed manifest, or clashing names.
ImportedProduct importProduct(const std::string& source, const ImportOptions& o);

// The product.json text, with mesh paths `meshes/<file name>`.
std::string importedProductJson(const ImportedProduct& imported, const std::vector<std::string>& meshPaths);

}  // namespace asmplan
