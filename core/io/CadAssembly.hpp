// Reads a STEP (AP203, AP214, AP242) or IGES file into its assembly tree of
// tessellated parts, in millimetres, in the assembled pose.
//
// Why a separate library (asmplan_cad): the planner works on meshes, and CAD
// exports are where real assemblies come from; Open CASCADE, which reads
// them, is large, so only what needs CAD files links it, and this header
// speaks only std, Eigen and asmplan types (no OCCT header leaks out).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/Mesh.hpp"
#include "core/mesh/MeshLoader.hpp"

namespace asmplan {

// One leaf instance of the assembly tree: a part in its assembled pose.
struct CadPart {
  // Unique among the parts and subassemblies: the instance's name, else its
  // shape's name, else "part"; repeats get _2, _3, ...; the characters
  // + | , and space become _ (the command line separates names with them).
  std::string name;
  // Closed and facing outward where the CAD solid is: faces are meshed
  // within a chordal deflection of min(0.02 mm, 1e-3 of the shape's bounding
  // box diagonal, but not below 1e-4 mm), so surfaces that touch in the CAD
  // model stay within a 0.1 mm contact tolerance; vertices are shared per
  // solid. In the global frame, in mm.
  TriangleMesh mesh;
  // The instance's colour, else its shape's (surface colour first), in 0..1.
  std::optional<std::array<float, 3>> colour;
  // The index of the shape the instance refers to: the eight instances of
  // one bolt share it, so parts with equal indices are candidates for a
  // group of interchangeable parts (their meshes are the same, moved).
  int shape = 0;
};

// An inner node of the assembly tree (not the root).
struct CadSubassembly {
  std::string name;        // unique, made like the parts' names
  std::vector<int> parts;  // every leaf part below it, into CadAssembly::parts, ascending
  int parent = -1;         // into CadAssembly::subassemblies; -1 when directly under the root
};

struct CadAssembly {
  std::string name;        // the root product's name, else the file's stem
  // The length unit the file declares ("mm", "m", "inch", ...; several
  // separated by ", "; "" when unknown), for messages: meshes are in mm.
  std::string sourceUnit;
  std::vector<CadPart> parts;                 // depth first, in the file's order
  std::vector<CadSubassembly> subassemblies;  // a parent before its children
  std::vector<std::string> warnings;          // one sentence each: what was skipped or is suspect, and why
};

// Whether the path names a STEP or IGES file by its extension: .step, .stp,
// .iges, .igs, in any case.
bool isCadFile(const std::string& path);

// Reads the whole file. Shapes without faces (points, curves, empty
// compounds) are skipped with a warning; a compound of solids that is not an
// assembly is one part. IGES keeps no assembly (as Open CASCADE translates
// it): each body of the file is a part, its trimmed surfaces sewn into a
// solid, usually without a name ("part", "part_2", ...).
// Throws InputError(path, place, reason) when the file is missing, not STEP
// or IGES, unreadable, holds no faces, or a part gives no triangles or
// exceeds `limits` (triangles per part, coordinates in mm, the file's size).
// Calls are serialised: Open CASCADE's translators share global settings.
CadAssembly readCadAssembly(const std::string& path, const MeshLimits& limits = {});

}  // namespace asmplan
