#include "core/ClusterProposal.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/Connectivity.hpp"
#include "core/MeshShape.hpp"
#include "core/Hierarchy.hpp"

namespace asmplan {

namespace {

// The direction along which `moving` leaves `fixed`, or -1.
int freeDirection(const DirectionalBlocking& b, const PartSet& moving, const PartSet& fixed) {
  for (int d = 0; d < b.directionCount(); ++d)
    if (b.free(d, moving, fixed)) return d;
  return -1;
}

std::string largestPart(const Product& p, const PartSet& s) {
  int best = s.lowest();
  double size = -1;
  s.forEach([&](int i) {
    const Part& part = p.parts[static_cast<std::size_t>(i)];
    const double d = part.mesh ? part.mesh->bounds().diagonal().norm() : 0;
    if (d > size) size = d, best = i;
  });
  return p.parts[static_cast<std::size_t>(best)].name;
}

std::vector<ProposedSet> proposeGroups(const Product& p, const DirectionSet& dirs, const DirectionalBlocking& b) {
  const int n = p.partCount();
  std::vector<MeshShape> keys;
  for (const auto& part : p.parts) keys.push_back(part.mesh ? meshShape(*part.mesh) : MeshShape{});
  std::vector<int> shapeClass(static_cast<std::size_t>(n), -1);
  std::vector<PartSet> classes;
  for (int i = 0; i < n; ++i) {
    if (!p.parts[static_cast<std::size_t>(i)].mesh) continue;
    for (std::size_t c = 0; c < classes.size() && shapeClass[static_cast<std::size_t>(i)] < 0; ++c)
      if (sameShape(keys[static_cast<std::size_t>(classes[c].lowest())], keys[static_cast<std::size_t>(i)]))
        shapeClass[static_cast<std::size_t>(i)] = static_cast<int>(c), classes[c].set(i);
    if (shapeClass[static_cast<std::size_t>(i)] < 0) {
      shapeClass[static_cast<std::size_t>(i)] = static_cast<int>(classes.size());
      classes.push_back(PartSet::single(i));
    }
  }
  std::vector<ProposedSet> out;
  for (const PartSet& cls : classes) {
    if (cls.count() < 2) continue;
    // Same role: the same partners outside the shape class by the same
    // operations.
    std::map<std::set<std::pair<int, int>>, PartSet> roles;
    cls.forEach([&](int i) {
      std::set<std::pair<int, int>> r;
      for (const auto& l : p.liaisons) {
        if (l.a == i && !cls.test(l.b)) r.emplace(l.b, l.operation);
        if (l.b == i && !cls.test(l.a)) r.emplace(l.a, l.operation);
      }
      roles[r].set(i);
    });
    for (const auto& [role, sameRole] : roles) {
      // Then one way out of the assembled product for all of them; failing
      // that, those that share their first way out.
      PartSet partners;
      for (const auto& [k, op] : role) partners.set(k);
      std::vector<std::pair<PartSet, int>> ways;
      if (const int d = freeDirection(b, sameRole, partners); d >= 0) {
        ways.emplace_back(sameRole, d);
      } else {
        std::map<int, PartSet> byWay;
        sameRole.forEach([&](int i) {
          const int w = freeDirection(b, PartSet::single(i), partners);
          if (w >= 0) byWay[w].set(i);
        });
        for (const auto& [w, members] : byWay)
          if (b.free(w, members, partners)) ways.emplace_back(members, w);
      }
      for (const auto& [members, way] : ways) {
        if (members.count() < 2 || partners.none()) continue;
        Product probe = p;
        probe.interchangeable.clear();
        probe.interchangeable.push_back({"g", members});
        if (!interchangeableProblem(probe, 0).empty()) continue;  // roles inside the class differ
        ProposedSet g;
        g.set.name = p.parts[static_cast<std::size_t>(members.lowest())].name + "_x" + std::to_string(members.count());
        g.set.parts = members;
        std::string partners;
        for (const auto& [k, op] : role)
          partners += (partners.empty() ? "" : ", ") + p.parts[static_cast<std::size_t>(k)].name;
        g.evidence = std::to_string(members.count()) + " parts of the same mesh, each joined to " +
                     (partners.empty() ? std::string("nothing else") : partners) + ", all leaving along " +
                     dirs.names[static_cast<std::size_t>(way)] + " together away from them";
        out.push_back(std::move(g));
      }
    }
  }
  return out;
}

struct Unit {
  PartSet parts;
  bool group = false;
};

class Clusterer {
 public:
  Clusterer(const Product& p, const DirectionSet& dirs, const DirectionalBlocking& b, const ClusterOptions& o,
            ClusterProposal& out)
      : p_(p), dirs_(dirs), b_(b), o_(o), out_(out), adj_(p.adjacency()) {}

  // Takes subassemblies out of the level `level` (its units) until at most
  // maxUnits remain, then recurses into each one taken out.
  void split(const std::string& name, const PartSet& level, std::vector<Unit> units) {
    std::vector<std::pair<std::string, std::vector<Unit>>> inner;
    while (static_cast<int>(units.size()) > o_.maxUnits) {
      const Candidate best = bestCandidate(level, units);
      if (best.units.empty()) {
        out_.unresolved.push_back((name.empty() ? std::string("the whole product") : "\"" + name + "\"") + " keeps " +
                                  std::to_string(units.size()) +
                                  " units: no connected set of them leaves the rest in one piece");
        break;
      }
      Unit merged;
      std::vector<Unit> members, rest;
      for (std::size_t u = 0; u < units.size(); ++u) {
        if (std::find(best.units.begin(), best.units.end(), u) != best.units.end()) {
          merged.parts |= units[u].parts;
          members.push_back(units[u]);
        } else {
          rest.push_back(units[u]);
        }
      }
      ProposedSet s;
      s.set.parts = merged.parts;
      s.set.name = "sub" + std::to_string(++count_) + "_" + largestPart(p_, merged.parts);
      const std::string of = name.empty() ? std::string("the product") : name;
      s.evidence = std::to_string(merged.parts.count()) + " parts that " +
                   (best.restLeaves ? "the rest of " + of + " leaves" : "leave the rest of " + of) +
                   " in one piece along " + dirs_.names[static_cast<std::size_t>(best.direction)];
      out_.subassemblies.push_back(s);
      inner.emplace_back(s.set.name, std::move(members));
      rest.push_back(merged);
      units = std::move(rest);
    }
    for (auto& [n, members] : inner) {
      PartSet parts;
      for (const auto& u : members) parts |= u.parts;
      split(n, parts, std::move(members));
    }
  }

 private:
  struct Candidate {
    std::vector<std::size_t> units;  // empty: none
    int direction = 0;
    bool restLeaves = false;  // the rest of the level leaves these units (along the direction)
  };

  // The most balanced candidate of the level.
  Candidate bestCandidate(const PartSet& level, const std::vector<Unit>& units) {
    const std::size_t m = units.size();
    std::vector<int> unitOf(static_cast<std::size_t>(p_.partCount()), -1);
    for (std::size_t u = 0; u < m; ++u) units[u].parts.forEach([&](int i) { unitOf[static_cast<std::size_t>(i)] = static_cast<int>(u); });
    std::set<std::vector<std::size_t>> seen;
    Candidate best;
    std::size_t bestScore = 0;
    for (int d = 0; d < b_.directionCount(); ++d) {
      for (std::size_t start = 0; start < m; ++start) {
        // The units that must move with `start` along d: closed under "is
        // blocked by" within the level.
        std::vector<char> in(m, 0);
        std::vector<std::size_t> stack{start};
        in[start] = 1;
        while (!stack.empty()) {
          const std::size_t u = stack.back();
          stack.pop_back();
          units[u].parts.forEach([&](int i) {
            (b_.blockers(d, i) & level).forEach([&](int k) {
              const int v = unitOf[static_cast<std::size_t>(k)];
              if (v >= 0 && !in[static_cast<std::size_t>(v)]) in[static_cast<std::size_t>(v)] = 1, stack.push_back(static_cast<std::size_t>(v));
            });
          });
        }
        std::vector<std::size_t> c;
        for (std::size_t u = 0; u < m; ++u)
          if (in[u]) c.push_back(u);
        // A candidate and its complement (which leaves along -d).
        for (int side = 0; side < 2; ++side) {
          std::vector<std::size_t> cand;
          for (std::size_t u = 0; u < m; ++u)
            if (static_cast<bool>(in[u]) == (side == 0)) cand.push_back(u);
          if (cand.size() < 2 || cand.size() + 1 > m || !seen.insert(cand).second) continue;
          PartSet cp;
          bool allGroups = true;
          for (std::size_t u : cand) cp |= units[u].parts, allGroups = allGroups && units[u].group;
          const PartSet rest = level.minus(cp);
          if (allGroups || !connectedSet(adj_, cp) || !connectedSet(adj_, rest)) continue;
          if (std::find(p_.unstable.begin(), p_.unstable.end(), cp) != p_.unstable.end()) continue;
          // Balanced in units: the smaller of the two unit counts it leaves
          // (the new subassembly's, and the level's with it as one unit).
          const std::size_t score = std::min(cand.size(), m - cand.size() + 1);
          if (score > bestScore) {
            bestScore = score;
            best = {cand, d, side == 1};
          }
        }
      }
    }
    return best;
  }

  const Product& p_;
  const DirectionSet& dirs_;
  const DirectionalBlocking& b_;
  const ClusterOptions& o_;
  ClusterProposal& out_;
  std::vector<PartSet> adj_;
  int count_ = 0;
};

}  // namespace

ClusterProposal proposeClusters(const Product& p, const DirectionSet& directions, const DirectionalBlocking& blocking,
                                const ClusterOptions& options) {
  ClusterProposal out;
  out.interchangeable = proposeGroups(p, directions, blocking);
  std::vector<Unit> units;
  PartSet grouped;
  for (const auto& g : out.interchangeable) {
    units.push_back({g.set.parts, true});
    grouped |= g.set.parts;
  }
  for (int i = 0; i < p.partCount(); ++i)
    if (!grouped.test(i)) units.push_back({PartSet::single(i), false});
  std::sort(units.begin(), units.end(), [](const Unit& a, const Unit& b) { return a.parts.lowest() < b.parts.lowest(); });
  Clusterer c(p, directions, blocking, options, out);
  c.split("", p.allParts(), std::move(units));
  std::stable_sort(out.subassemblies.begin(), out.subassemblies.end(), [](const ProposedSet& a, const ProposedSet& b) {
    return a.set.parts.count() > b.set.parts.count();
  });
  return out;
}

}  // namespace asmplan
