#include "core/model/Product.hpp"

#include "core/support/ClosestName.hpp"
#include "core/model/Connectivity.hpp"
#include "core/support/Remedy.hpp"

namespace asmplan {

int Product::partIndex(const std::string& name) const {
  for (int i = 0; i < partCount(); ++i)
    if (parts[i].name == name) return i;
  return -1;
}

std::string Product::partNameHint(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& part : parts) names.push_back(part.name);
  if (std::string hint = didYouMean(name, names); !hint.empty()) return hint;
  constexpr std::size_t kListed = 10;
  std::string list;
  for (std::size_t k = 0; k < names.size() && k < kListed; ++k) list += (k ? ", " : "") + names[k];
  if (names.size() > kListed)
    return " (the parts: " + list + " and " + std::to_string(names.size() - kListed) +
           " more" + remedyClause(Remedy::ListParts, "; ", " lists them") + ")";
  return " (the parts: " + list + ")";
}

std::vector<PartSet> Product::adjacency() const {
  std::vector<PartSet> adj(parts.size());
  for (const auto& l : liaisons) {
    adj[l.a].set(l.b);
    adj[l.b].set(l.a);
  }
  return adj;
}

std::string Product::partSetName(const PartSet& s) const {
  std::string out;
  s.forEach([&](int i) {
    if (!out.empty()) out += '+';
    out += parts[i].name;
  });
  return out;
}

std::vector<Product::WayOut> Product::declaredWaysOut() const {
  std::vector<WayOut> ways;
  for (const auto& l : liaisons)
    if (l.hasLeaves) ways.push_back({l.leavesPart, l.leavesPart == l.a ? l.b : l.a, l.leavesAlong});
  ways.insert(ways.end(), waysOut.begin(), waysOut.end());
  return ways;
}

const Liaison* Product::liaisonBetween(int i, int j) const {
  for (const auto& l : liaisons)
    if ((l.a == i && l.b == j) || (l.a == j && l.b == i)) return &l;
  return nullptr;
}

bool isConnected(const std::vector<PartSet>& adjacency, const PartSet& s) { return connectedSet(adjacency, s); }

std::vector<PartSet> liaisonComponents(const Product& p) {
  const auto adj = p.adjacency();
  std::vector<PartSet> comps;
  PartSet left = p.allParts();
  while (left.any()) {
    comps.push_back(reachable(adj, left, left.lowest()));
    left = left.minus(comps.back());
  }
  return comps;
}

}  // namespace asmplan
