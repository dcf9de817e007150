#include "core/model/Hierarchy.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include "core/model/Connectivity.hpp"
#include "core/mesh/MeshShape.hpp"

namespace asmplan {

namespace {

// The liaison partners of part i outside `group`, with the operation of each.
std::set<std::pair<int, int>> roleOf(const Product& p, int i, const PartSet& group) {
  std::set<std::pair<int, int>> r;
  for (const auto& l : p.liaisons) {
    if (l.a == i && !group.test(l.b)) r.emplace(l.b, l.operation);
    if (l.b == i && !group.test(l.a)) r.emplace(l.a, l.operation);
  }
  return r;
}

}  // namespace

std::string subassemblyProblem(const Product& p, std::size_t k) {
  const NamedPartSet& s = p.subassemblies[k];
  if (s.name.empty()) return "a subassembly needs a name";
  if (s.parts.count() < 2) return "a subassembly has at least two parts";
  if (s.parts == p.allParts()) return "the whole product is not declared as a subassembly: it is the top level already";
  if (!isConnected(p.adjacency(), s.parts)) return "\"" + s.name + "\" is not connected through its liaisons";
  for (const auto& u : p.unstable)
    if (u == s.parts) return "\"" + s.name + "\" is declared unstable, so it cannot be built on its own";
  for (std::size_t j = 0; j < k; ++j) {
    const NamedPartSet& o = p.subassemblies[j];
    if (o.name == s.name) return "duplicate subassembly name \"" + s.name + "\"";
    if (o.parts == s.parts) return "\"" + s.name + "\" has the same parts as \"" + o.name + "\"";
    const PartSet both = o.parts & s.parts;
    if (both.any() && !(both == o.parts) && !(both == s.parts))
      return "\"" + s.name + "\" and \"" + o.name + "\" share " + p.partSetName(both) +
             " without one holding the other (subassemblies are nested or disjoint)";
  }
  return "";
}

std::string interchangeableProblem(const Product& p, std::size_t k) {
  const NamedPartSet& g = p.interchangeable[k];
  if (g.name.empty()) return "a group of interchangeable parts needs a name";
  if (g.parts.count() < 2) return "a group of interchangeable parts has at least two parts";
  if (g.parts.count() > 100) return "a group of interchangeable parts has at most 100 parts";
  for (std::size_t j = 0; j < k; ++j) {
    const NamedPartSet& o = p.interchangeable[j];
    if (o.name == g.name) return "duplicate group name \"" + g.name + "\"";
    if (o.parts.intersects(g.parts))
      return "\"" + g.name + "\" shares " + p.partSetName(o.parts & g.parts) + " with the group \"" + o.name + "\"";
  }
  for (const auto& s : p.subassemblies) {
    const PartSet both = s.parts & g.parts;
    if (both.any() && !(both == g.parts))
      return "\"" + g.name + "\" lies partly inside the subassembly \"" + s.name + "\" (" + p.partSetName(both) +
             "): a group is held together, so it lies wholly inside or outside";
  }
  const int first = g.parts.lowest();
  const auto role = roleOf(p, first, g.parts);
  const Part& a = p.parts[static_cast<std::size_t>(first)];
  const bool meshes = a.mesh != nullptr;
  const MeshShape shape = meshes ? meshShape(*a.mesh) : MeshShape{};
  std::string problem;
  g.parts.forEach([&](int i) {
    if (!problem.empty() || i == first) return;
    const Part& b = p.parts[static_cast<std::size_t>(i)];
    if (meshes && b.mesh) {
      const MeshShape t = meshShape(*b.mesh);
      if (!sameShape(t, shape))
        problem = "\"" + b.name + "\" and \"" + a.name + "\" have different meshes (" + shapeText(t) + " against " +
                  shapeText(shape) + "): interchangeable parts are the same part";
    }
    if (problem.empty() && roleOf(p, i, g.parts) != role)
      problem = "\"" + b.name + "\" and \"" + a.name +
                "\" have different liaisons to the rest (interchangeable parts have the same partners, by the same "
                "operations)";
  });
  return problem;
}

Hierarchy::Hierarchy(const Product& p) {
  const int n = p.partCount();
  for (std::size_t k = 0; k < p.subassemblies.size(); ++k)
    if (const std::string why = subassemblyProblem(p, k); !why.empty()) throw std::invalid_argument(why);
  for (std::size_t k = 0; k < p.interchangeable.size(); ++k)
    if (const std::string why = interchangeableProblem(p, k); !why.empty()) throw std::invalid_argument(why);
  hasGroups_ = !p.interchangeable.empty();

  // Levels: the whole product, then the declared subassemblies largest first,
  // each under the smallest level before it that holds it.
  std::vector<std::size_t> order(p.subassemblies.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return p.subassemblies[x].parts.count() > p.subassemblies[y].parts.count();
  });
  levels_.push_back({"", p.allParts(), -1, {}});
  for (std::size_t k : order) {
    HierarchyLevel l{p.subassemblies[k].name, p.subassemblies[k].parts, 0, {}};
    for (int j = static_cast<int>(levels_.size()) - 1; j >= 0; --j)
      if ((levels_[j].parts & l.parts) == l.parts) {
        l.parent = j;
        break;
      }
    levels_.push_back(std::move(l));
  }
  deepest_.assign(static_cast<std::size_t>(n), 0);
  for (std::size_t j = 1; j < levels_.size(); ++j)  // later levels are smaller, so deeper
    levels_[j].parts.forEach([&](int i) { deepest_[static_cast<std::size_t>(i)] = static_cast<int>(j); });

  // Units of each level, keyed by their lowest part to keep product order.
  std::vector<std::map<int, HierarchyUnit>> units(levels_.size());
  for (std::size_t j = 1; j < levels_.size(); ++j)
    units[static_cast<std::size_t>(levels_[j].parent)][levels_[j].parts.lowest()] =
        HierarchyUnit{levels_[j].parts, static_cast<int>(j), -1};
  PartSet grouped;
  for (std::size_t k = 0; k < p.interchangeable.size(); ++k) {
    const PartSet& gp = p.interchangeable[k].parts;
    grouped |= gp;
    units[static_cast<std::size_t>(levelOf(gp))][gp.lowest()] = HierarchyUnit{gp, -1, static_cast<int>(k)};
  }
  for (int i = 0; i < n; ++i)
    if (!grouped.test(i)) units[static_cast<std::size_t>(deepest_[static_cast<std::size_t>(i)])][i] =
        HierarchyUnit{PartSet::single(i), -1, -1};
  for (std::size_t j = 0; j < levels_.size(); ++j)
    for (auto& [lowest, u] : units[j]) levels_[j].units.push_back(std::move(u));
}

int Hierarchy::levelOf(const PartSet& s) const {
  int l = deepest_[static_cast<std::size_t>(s.lowest())];
  while (l > 0 && !((levels_[static_cast<std::size_t>(l)].parts & s) == s)) l = levels_[static_cast<std::size_t>(l)].parent;
  return l;
}

}  // namespace asmplan
