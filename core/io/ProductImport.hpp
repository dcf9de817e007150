// A product from a CAD export: a folder of meshes (one part per file, named
// after the file), a manifest listing them (like those of ../shared/data),
// one multi-mesh file (a part per node: glTF nodes, OBJ groups) or a STEP or
// IGES assembly (a part per leaf instance; its subassemblies and the
// instances of one shape become declared subassemblies and groups of
// interchangeable parts), in the assembled pose, in one frame. The liaisons come from contacts
// (core/mesh/ContactDetection.hpp); each becomes a joint and an operation:
//   planar contact        -> planar joint, "place"
//   cylindrical contact   -> cylindrical joint, "insert"
//   a fastener-like part  -> rigid joints, "screw" (a part long along one axis
//                            whose cylindrical contacts with two or more parts
//                            share that axis)
//   interpenetrating      -> along a cylinder: a fit (rigid, "press", free
//                            along its axis); on a thread's flanks: a fit,
//                            "screw"; otherwise rigid, "press", reported
//   anything else         -> rigid joint, "place"
// Every liaison carries its evidence: they are guesses to review.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/io/CadAssembly.hpp"
#include "core/mesh/ComponentGaps.hpp"
#include "core/mesh/ContactDetection.hpp"
#include "core/model/Product.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/support/WorkerThreads.hpp"

namespace asmplan {

struct ImportOptions {
  std::string name;        // default: the folder's (or the manifest's product) name
  // 0: 0.1 mm, at most 1e-3 and at least 1e-4 of the product's diagonal
  double tolerance = 0;
  std::string units;       // the meshes' unit: mm, cm, m or in ("": the manifest's, else mm)
  std::string unitsName = "units";  // how messages name `units` (the command line: its option)
  // Reads a STEP or IGES file (readCadAssembly of the asmplan_cad library,
  // which core does not link); unset: such files are refused.
  std::function<CadAssembly(const std::string&)> readCad;
  bool flatten = false;  // a CAD file's assembly tree gives no declared subassemblies
  bool stability = true;  // propose a gravity direction and a base from the geometry
  bool analyse = false;   // ImportedProduct::analysis even without a stability proposal
  unsigned threads = machineThreads();  // for the blocking relation (core/graph/ProductAnalysis)
};

struct ImportedProduct {
  Product product;                     // parts with meshes and liaisons, ready to plan
  std::vector<std::string> meshFiles;  // per part: the source mesh file ("": a part of one multi-mesh file)
  std::vector<Contact> contacts;       // per liaison, in order
  std::vector<std::string> evidence;   // per liaison: the guess, in words
  std::vector<int> fasteners;          // parts taken for fasteners
  std::vector<std::vector<int>> components;  // of the contact graph (one when connected)
  std::vector<ComponentGap> gaps;            // the closest pairs that would join them
  // Interpenetrations that are no thread or press fit: each in words, with
  // the line of product.json that accepts it (they block in every direction).
  std::vector<std::string> overlaps;
  std::vector<char> coloured;  // per part: its colour came from the source (a CAD file)
  // From a CAD file's assembly tree and shared shapes: why each declared
  // subassembly and group is there, and what was left out and why.
  std::vector<std::string> subassemblyEvidence, groupEvidence, leftOut;
  // The gravity direction and base proposed (product.json "stability"), why,
  // or why none was: the product stands along no axis.
  std::string stabilityEvidence;
  // The product as written, analysed (directions, blocking, stability):
  // what `plan` would compute on it. Set with a stability proposal or
  // ImportOptions::analyse.
  std::shared_ptr<const ProductAnalysis> analysis;
};

// Throws InputError naming the file for a missing source, an unreadable
// mesh, a folder without meshes, a malformed manifest, or clashing names.
ImportedProduct importProduct(const std::string& source, const ImportOptions& o);

// The product.json text, with mesh paths `meshes/<file name>`.
std::string importedProductJson(const ImportedProduct& imported, const std::vector<std::string>& meshPaths);

}  // namespace asmplan
