#include "core/Product.hpp"

namespace asmplan {

int Product::partIndex(const std::string& name) const {
  for (int i = 0; i < partCount(); ++i)
    if (parts[i].name == name) return i;
  return -1;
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

bool isConnected(const std::vector<PartSet>& adjacency, const PartSet& s) {
  const int start = s.lowest();
  if (start < 0) return false;
  PartSet reached = PartSet::single(start);
  PartSet frontier = reached;
  while (frontier.any()) {
    PartSet next;
    frontier.forEach([&](int i) { next |= adjacency[i]; });
    next = (next & s).minus(reached);
    reached |= next;
    frontier = next;
  }
  return reached == s;
}

std::vector<PartSet> liaisonComponents(const Product& p) {
  const auto adj = p.adjacency();
  std::vector<PartSet> comps;
  PartSet left = p.allParts();
  while (left.any()) {
    PartSet comp = PartSet::single(left.lowest());
    PartSet frontier = comp;
    while (frontier.any()) {
      PartSet next;
      frontier.forEach([&](int i) { next |= adj[i]; });
      next = next.minus(comp);
      comp |= next;
      frontier = next;
    }
    comps.push_back(comp);
    left = left.minus(comp);
  }
  return comps;
}

}  // namespace asmplan
