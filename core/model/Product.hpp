// The product model: parts, liaisons and the planning options of a product.
// Built once by a loader (or a synthetic family), validated, then read-only.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/model/Joint.hpp"
#include "core/mesh/Mesh.hpp"
#include "core/model/PartSet.hpp"

namespace asmplan {

struct Part {
  std::string name;
  std::string meshFile;  // as written in the product file, relative to it
  std::string meshPath;  // resolved path
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // part frame -> global frame
  std::array<float, 3> colour{0.7f, 0.7f, 0.7f};
  std::shared_ptr<const TriangleMesh> mesh;  // in the part frame; null without geometry
};

// An operation type and what it costs (concepts §4).
struct Operation {
  std::string name;
  int complexity = 1;
  int disassemblyComplexity = 1;
};

// A thread or a press fit that the meshes model as interpenetrating solids
// (product.json "fit"): the pair is tested for blocking with the inner part
// drawn in towards the axis until the two no longer cross, so it slides
// along the axis and is held across it (core/feasibility/Interference.hpp).
struct LiaisonFit {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // on the axis
  int inside = -1;  // the inner part (a or b); -1: the one whose crossing faces look away from the axis
};

struct Liaison {
  int a = 0, b = 0;  // part indices, a != b
  Joint joint;
  int operation = 0;  // index into Product::operations
  bool hasFit = false;  // (not std::optional: GCC 12 warns falsely on copying one with Eigen members)
  LiaisonFit fit;
  // product.json "overlap": "ignore": the meshes overlap by a modelling
  // error; the two parts never block each other.
  bool overlapIgnored = false;
  // product.json "seat": true: a fastener's head or a nut's face on the
  // part it clamps. Rigid once the fastener is screwed in, it holds
  // nothing before: stability does not count it as a hold.
  bool seat = false;
  // product.json "leaves": {"part": P, "along": v}: P leaves the other part
  // along v, by a path the straight-line test cannot see (a screw drawn out
  // through a window, a casing freed of a collar the model makes too big).
  bool hasLeaves = false;
  int leavesPart = -1;
  Eigen::Vector3d leavesAlong = Eigen::Vector3d::UnitZ();  // unit
};

// A split forced feasible or infeasible by the model, where geometry cannot tell.
struct SplitOverride {
  PartSet first, second;  // disjoint, both non-empty
  bool feasible = false;
  std::string reason;
  std::optional<Eigen::Vector3d> direction;  // for allowed splits: how `first` leaves
};

// A named set of parts the model declares (product.json "subassemblies" and
// "interchangeable").
struct NamedPartSet {
  std::string name;
  PartSet parts;
};

struct Product {
  std::string name;
  std::string units = "mm";
  std::string sourceFile;  // product.json, or "synthetic:..." for a family
  std::vector<Part> parts;
  std::vector<Liaison> liaisons;
  std::vector<Operation> operations;
  std::vector<Eigen::Vector3d> extraDirections;  // unit vectors
  // product.json top-level "leaves": [{"part": P, "from": Q, "along": v}]:
  // P leaves Q along v by a path the straight-line test cannot see, for two
  // parts that share no liaison (a gland inside a bracket's collar).
  struct WayOut {
    int part = -1, from = -1;
    Eigen::Vector3d along = Eigen::Vector3d::UnitZ();  // unit
  };
  std::vector<WayOut> waysOut;
  // Every declared way out: the liaisons' "leaves" and the top-level ones.
  std::vector<WayOut> declaredWaysOut() const;
  std::vector<PartSet> unstable;
  // Stability from geometry (product.json "stability", core/feasibility/Stability.hpp):
  // the direction gravity pulls in the assembled pose (unit), and the base
  // (fixture) part, -1 for none. Without gravity every connected
  // subassembly not declared unstable is stable.
  bool hasGravity = false;
  Eigen::Vector3d gravity = -Eigen::Vector3d::UnitZ();
  int base = -1;
  std::vector<SplitOverride> splitOverrides;
  // Hierarchical clustering: each declared subassembly is planned as one
  // part among the rest and on its own below (nested or disjoint, each
  // connected). Interchangeable parts (same mesh, same role) are always
  // held together and put in place by one operation. See core/model/Hierarchy.
  std::vector<NamedPartSet> subassemblies;
  std::vector<NamedPartSet> interchangeable;
  double contactTolerance = 0.1;
  bool hasGeometry = true;  // false: every split is feasible (synthetic families)
  bool hasDisassemblyWeights = false;
  // What loading found and fixed or could not fix, for the user ("FILE:
  // PLACE: what"): meshes turned the right way out, meshes that are not
  // closed surfaces. Never a reason to refuse the product.
  std::vector<std::string> warnings;

  int partCount() const { return static_cast<int>(parts.size()); }
  // -1 when no part has that name.
  int partIndex(const std::string& name) const;
  // What to add to "unknown part NAME": " (did you mean \"stick\"?)", or the
  // parts' names when none is close (the first 10, then how to list them all).
  std::string partNameHint(const std::string& name) const;
  PartSet allParts() const { return PartSet::firstN(partCount()); }
  // Liaison graph adjacency: adjacency()[i] holds the parts that share a liaison with i.
  std::vector<PartSet> adjacency() const;
  std::string partSetName(const PartSet& s) const;  // "cap+stick", product order
  // The liaison between parts i and j, or null.
  const Liaison* liaisonBetween(int i, int j) const;
};

// Whether s is connected through liaisons among its own parts.
bool isConnected(const std::vector<PartSet>& adjacency, const PartSet& s);

// The connected components of the whole liaison graph, in product order.
std::vector<PartSet> liaisonComponents(const Product& p);

}  // namespace asmplan
