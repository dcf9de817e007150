// Hierarchical clustering of a product (concepts §2, planned at real scale):
// the subassemblies a model declares are planned as one part among the rest
// (the upper level) and on their own below; interchangeable parts are held
// together as one unit and put in place by one operation. The levels form a
// tree: the whole product at the top, each declared subassembly below the
// smallest one that holds it.
#pragma once

#include <string>
#include <vector>

#include "core/model/PartSet.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

struct HierarchyUnit {
  PartSet parts;
  int level = -1;  // the level this unit is (a declared subassembly), or -1
  int group = -1;  // index into Product::interchangeable, or -1
};

struct HierarchyLevel {
  std::string name;  // "" for the whole product
  PartSet parts;
  int parent = -1;
  // What the level is planned over: its child subassemblies, its groups of
  // interchangeable parts and its remaining single parts, in product order
  // of their lowest part.
  std::vector<HierarchyUnit> units;
};

class Hierarchy {
 public:
  // The product's declared subassemblies must be valid (see the problem
  // functions below); throws std::invalid_argument otherwise.
  explicit Hierarchy(const Product& p);

  // Nothing declared: every level is the whole product over its parts.
  bool flat() const { return levels_.size() == 1 && !hasGroups_; }
  bool hasGroups() const { return hasGroups_; }
  const std::vector<HierarchyLevel>& levels() const { return levels_; }
  // The smallest level holding every part of s (s non-empty).
  int levelOf(const PartSet& s) const;

 private:
  std::vector<HierarchyLevel> levels_;
  std::vector<int> deepest_;  // per part
  bool hasGroups_ = false;
};

// What is wrong with p.subassemblies[k] given the ones before it, or "".
std::string subassemblyProblem(const Product& p, std::size_t k);
// What is wrong with p.interchangeable[k] given the subassemblies and the
// groups before it, or "". Members need the same mesh (when meshes are
// loaded: triangles, area and volume) and the same role (the same liaison
// partners outside the group, by the same operations).
std::string interchangeableProblem(const Product& p, std::size_t k);

}  // namespace asmplan
