#include "core/search/ClusterProposal.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "core/model/Connectivity.hpp"
#include "core/search/GreedyDisassembly.hpp"
#include "core/model/Hierarchy.hpp"
#include "core/mesh/MeshShape.hpp"
#include "core/search/NoPlanReason.hpp"
#include "core/search/PlanSearch.hpp"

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

// Where a subassembly's evidence names the level it is taken out of.
constexpr const char* kLevelMark = "\x1f";

// "subK_PART", numbered in order (largest first), after the largest part
// that is the subassembly's own: not in a subassembly nested in it, so that
// nested subassemblies (a chassis, the chassis with its wheels, ...) are
// told apart. The evidence then names the level each is taken out of.
void nameSubassemblies(const Product& p, std::vector<ProposedSet>& subs) {
  for (std::size_t k = 0; k < subs.size(); ++k) {
    PartSet own = subs[k].set.parts;
    for (const auto& other : subs)
      if (other.set.parts.subsetOf(subs[k].set.parts) && !(other.set.parts == subs[k].set.parts)) own = own.minus(other.set.parts);
    subs[k].set.name = "sub" + std::to_string(k + 1) + "_" + largestPart(p, own.any() ? own : subs[k].set.parts);
  }
  for (auto& s : subs) {
    std::string level = "the product";
    int smallest = p.partCount() + 1;
    for (const auto& other : subs)
      if (s.set.parts.subsetOf(other.set.parts) && !(s.set.parts == other.set.parts) && other.set.parts.count() < smallest)
        smallest = other.set.parts.count(), level = other.set.name;
    for (std::size_t at; (at = s.evidence.find(kLevelMark)) != std::string::npos;) s.evidence.replace(at, 1, level);
  }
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

// What a level of the hierarchy costs to build, or why it cannot be built.
struct Verdict {
  bool ok = false;
  Cost cost = 0;
  std::string why;
};

class Clusterer {
 public:
  Clusterer(const ProductAnalysis& a, const ClusterOptions& o, ClusterProposal& out)
      : a_(a), p_(a.product()), dirs_(a.directions()), b_(*a.blocking()), o_(o), out_(out), adj_(p_.adjacency()) {}

  // Takes subassemblies out of the level (its units) until at most maxUnits
  // remain, each one only if it can itself be taken apart and, once the
  // level is small enough, only if the level then plans with it as one
  // unit; among the candidates that pass that last check, the cheapest in
  // total. Returns what the level (with everything below it) costs.
  Verdict solve(const std::string& name, const PartSet& level, std::vector<Unit> units, int depth = 0) {
    if (auto it = memo_.find(level); it != memo_.end() && !it->second.ok) return it->second;  // failed before
    const Verdict v = solveOnce(name, level, std::move(units), depth);
    if (!v.ok) memo_[level] = v;
    return v;
  }

  // Cheapest among candidates is looked for at the top level only; below
  // it the first candidate that builds is taken (the search would grow as
  // the number of candidates to the power of the depth).
  Verdict solveOnce(const std::string& name, const PartSet& level, std::vector<Unit> units, int depth) {
    const std::string of = name.empty() ? std::string("the product") : name;
    if (exhausted()) return {false, 0, stopped()};
    Cost below = 0;  // what the subassemblies taken out of this level cost to build
    while (static_cast<int>(units.size()) > o_.maxUnits) {
      const std::vector<Candidate> cands = candidates(level, units);
      struct Choice {
        std::vector<ProposedSet> proposals;
        std::vector<Unit> units;
        Cost cost = 0, inner = 0;
      };
      std::optional<Choice> best;
      int tried = 0;
      for (const Candidate& c : cands) {
        if (tried == o_.candidatesTried || exhausted()) break;
        ++tried;
        const std::size_t mark = proposals_.size();
        Unit merged;
        std::vector<Unit> members, rest;
        for (std::size_t u = 0; u < units.size(); ++u) {
          if (std::find(c.units.begin(), c.units.end(), u) != c.units.end()) {
            merged.parts |= units[u].parts;
            members.push_back(units[u]);
          } else {
            rest.push_back(units[u]);
          }
        }
        ProposedSet s;
        s.set.parts = merged.parts;
        // Named by its parts until the proposal is final; the level it is
        // taken out of is named in the evidence then (kLevelMark).
        s.set.name = brief(merged.parts);
        s.evidence = std::to_string(merged.parts.count()) + " parts that " +
                     (c.restLeaves ? "the rest of " + std::string(kLevelMark) + " leaves"
                                   : "leave the rest of " + std::string(kLevelMark)) +
                     " in one piece along " +
                     dirs_.names[static_cast<std::size_t>(c.direction)];
        proposals_.push_back(s);
        const Verdict inner = solve(s.set.name, merged.parts, std::move(members), depth + 1);
        if (!inner.ok) {
          out_.rejected.push_back(brief(merged.parts) + " as a subassembly of " + of +
                                  ": it cannot itself be taken apart (" + inner.why + ")");
          proposals_.resize(mark);
          continue;
        }
        proposals_[mark].evidence += "; its own best plan costs " + std::to_string(inner.cost);
        rest.push_back(merged);
        if (static_cast<int>(rest.size()) > o_.maxUnits) {  // more subassemblies to come: the first that builds
          best = Choice{{proposals_.begin() + static_cast<std::ptrdiff_t>(mark), proposals_.end()}, rest, inner.cost, inner.cost};
          proposals_.resize(mark);
          break;
        }
        const Verdict outer = plan(name, level, rest);
        if (!outer.ok) {
          out_.rejected.push_back(brief(merged.parts) + " as a subassembly of " + of + ": " + of +
                                  " then has no plan (" + outer.why + ")");
          proposals_.resize(mark);
          continue;
        }
        const Cost total = inner.cost + outer.cost;  // (what is below the level's other units is the same for all)
        if (!best || total < best->cost)
          best = Choice{{proposals_.begin() + static_cast<std::ptrdiff_t>(mark), proposals_.end()}, rest, total, inner.cost};
        proposals_.resize(mark);
        if (depth > 0) break;
      }
      if (!best) {
        Verdict v;
        v.why = (name.empty() ? std::string("the whole product") : "the subassembly " + name) + " keeps " +
                std::to_string(units.size()) + " units: " +
                (cands.empty() ? "no connected set of them leaves the rest in one piece"
                               : "none of the " + std::to_string(tried) + " sets of them tried builds on its own and with the rest");
        return v;
      }
      proposals_.insert(proposals_.end(), best->proposals.begin(), best->proposals.end());
      units = std::move(best->units);
      below += best->inner;
    }
    Verdict v = plan(name, level, units);
    v.cost += below;
    return v;
  }

  const std::vector<ProposedSet>& proposals() const { return proposals_; }

  // "a+b+c", or "14 parts (a+b+c+d, ...)" for a long set.
  std::string brief(const PartSet& s) const {
    if (s.count() <= 6) return p_.partSetName(s);
    PartSet first;
    int n = 0;
    s.forEach([&](int i) {
      if (n++ < 4) first.set(i);
    });
    return std::to_string(s.count()) + " parts (" + p_.partSetName(first) + ", ...)";
  }

  bool exhausted() const { return plansTried_ >= o_.maxTrials || o_.deadline.expired(); }
  std::string stopped() const {
    return "the search for clusters stopped after " + std::to_string(plansTried_) + " trial builds" +
           (o_.deadline.expired() ? " (time limit)" : "");
  }

 private:
  struct Candidate {
    std::vector<std::size_t> units;
    int direction = 0;
    bool restLeaves = false;  // the rest of the level leaves these units (along the direction)
    std::size_t score = 0;
  };

  // The best plan of the level over its units (with every subassembly
  // proposed so far below it), built from the level alone.
  Verdict plan(const std::string& name, const PartSet& level, const std::vector<Unit>& units) {
    // The same level over the same units is often tried again (another
    // candidate's level above, the same level after another merge).
    std::string key;
    auto put = [&](const PartSet& s) { key.append(reinterpret_cast<const char*>(s.w.data()), sizeof s.w); };
    put(level);
    std::vector<PartSet> sorted;
    for (const auto& u : units) sorted.push_back(u.parts);
    std::sort(sorted.begin(), sorted.end(), [](const PartSet& a, const PartSet& b) { return a.lexLess(b); });
    for (const auto& s : sorted) put(s);
    if (auto it = planned_.find(key); it != planned_.end()) return it->second;
    const Verdict v = planOnce(name, level, units);
    planned_[key] = v;
    return v;
  }

  Verdict planOnce(const std::string& name, const PartSet& level, const std::vector<Unit>& units) {
    Verdict v;
    if (exhausted()) return v.why = stopped(), v;
    ++plansTried_;
    Product probe = p_;
    probe.subassemblies.clear();
    probe.interchangeable.clear();
    for (const auto& s : proposals_) probe.subassemblies.push_back(s.set);
    if (!(level == p_.allParts()) &&
        std::none_of(proposals_.begin(), proposals_.end(), [&](const ProposedSet& s) { return s.set.parts == level; }))
      probe.subassemblies.push_back({name.empty() ? "the level" : name, level});
    std::stable_sort(probe.subassemblies.begin(), probe.subassemblies.end(),
                     [](const NamedPartSet& a, const NamedPartSet& b) { return a.parts.count() > b.parts.count(); });
    (void)units;  // the level's units are its groups, its declared subassemblies and its single parts
    for (const auto& g : groups_) probe.interchangeable.push_back(g);
    for (std::size_t k = 0; k < probe.subassemblies.size(); ++k)
      if (const std::string why = subassemblyProblem(probe, k); !why.empty()) return v.why = why, v;
    const SplitFeasibility feasibility(probe, dirs_, &b_);
    const Stability stability(probe, dirs_, &b_);
    BuildOptions bo;
    bo.root = level;
    bo.stability = &stability;
    bo.maxNodes = 2'000'000;
    bo.expandRootUnits = false;  // the subassemblies below were checked on their own
    bo.deadline = o_.deadline;
    const BuildResult r = buildAndOrGraph(probe, feasibility, dirs_, bo);
    if (r.status != BuildStatus::Complete) return v.why = noPlanReason(probe, r), v;
    // The cheapest joins of the level's units into the level.
    std::vector<std::uint32_t> blocks;
    for (const auto& u : units) {
      bool found = true;
      auto add = [&](const PartSet& s) {
        const long long id = r.graph.findNode(s);
        if (id >= 0) blocks.push_back(static_cast<std::uint32_t>(id));
        found = found && id >= 0;
      };
      if (u.group) u.parts.forEach([&](int i) { add(PartSet::single(i)); });
      else add(u.parts);
      if (!found)
        return v.why = p_.partSetName(u.parts) + " is never reached by feasible splits of " +
                       (name.empty() ? "the product" : name), v;
    }
    const PlanResult best = recoveryPlans(r.graph, probe, blocks, {});
    if (best.status != PlanStatus::Solved) return v.why = best.reason, v;
    v.ok = true;
    v.cost = best.cost;
    return v;
  }

  // The connected sets of units that leave the rest of the level in one
  // piece (closed under the blocking relation along a direction), with a
  // connected, stable rest: most balanced first.
  std::vector<Candidate> candidates(const PartSet& level, const std::vector<Unit>& units) {
    const std::size_t m = units.size();
    std::vector<int> unitOf(static_cast<std::size_t>(p_.partCount()), -1);
    for (std::size_t u = 0; u < m; ++u) units[u].parts.forEach([&](int i) { unitOf[static_cast<std::size_t>(i)] = static_cast<int>(u); });
    std::set<std::vector<std::size_t>> seen;
    std::vector<Candidate> out;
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
          if (!a_.stability().stable(cp) || !a_.stability().stable(rest)) continue;
          // Balanced in units: the smaller of the two unit counts it leaves
          // (the new subassembly's, and the level's with it as one unit).
          out.push_back({cand, d, side == 1, std::min(cand.size(), m - cand.size() + 1)});
        }
      }
    }
    std::stable_sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
    return out;
  }

 public:
  std::vector<NamedPartSet> groups_;

 private:
  const ProductAnalysis& a_;
  const Product& p_;
  const DirectionSet& dirs_;
  const DirectionalBlocking& b_;
  const ClusterOptions& o_;
  ClusterProposal& out_;
  std::vector<PartSet> adj_;
  std::vector<ProposedSet> proposals_;
  std::unordered_map<PartSet, Verdict, PartSetHash> memo_;
  std::unordered_map<std::string, Verdict> planned_;
  int plansTried_ = 0;
};

}  // namespace

ClusterProposal proposeClusters(const ProductAnalysis& analysis, const ClusterOptions& options) {
  const Product& p = analysis.product();
  ClusterProposal out;
  if (!analysis.inseparablePairs().empty()) {
    out.unresolved.push_back("the product has no plan even flat: " + analysis.inseparableReason());
    return out;
  }
  // Clusters only remove plans: a product small enough to build flat that
  // has no plan flat has none with clusters either.
  if (estimateCandidateSplits(p).splits <= options.flatCheckSplits) {
    BuildOptions bo;
    bo.deadline = Deadline::in(options.flatCheckSeconds);
    const BuildResult flat = analysis.buildGraph(bo);
    if (flat.status == BuildStatus::NotAssemblable ||
        (flat.status == BuildStatus::Complete && bestAssemblyPlans(flat.graph, p, {}).status != PlanStatus::Solved)) {
      out.unresolved.push_back("the product has no plan even flat: " + noPlanReason(p, flat));
      return out;
    }
  }
  out.interchangeable = proposeGroups(p, analysis.directions(), *analysis.blocking());
  // With the groups, then (should they break every plan) without them.
  for (int attempt = 0; attempt < 2; ++attempt) {
    std::vector<Unit> units;
    PartSet grouped;
    for (const auto& g : out.interchangeable) {
      units.push_back({g.set.parts, true});
      grouped |= g.set.parts;
    }
    for (int i = 0; i < p.partCount(); ++i)
      if (!grouped.test(i)) units.push_back({PartSet::single(i), false});
    std::sort(units.begin(), units.end(), [](const Unit& a, const Unit& b) { return a.parts.lowest() < b.parts.lowest(); });
    Clusterer c(analysis, options, out);
    for (const auto& g : out.interchangeable) c.groups_.push_back(g.set);
    const Verdict v = c.solve("", p.allParts(), std::move(units));
    if (v.ok) {
      out.subassemblies = c.proposals();
      out.cost = v.cost;
      out.plans = true;
      break;
    }
    out.subassemblies.clear();
    if (attempt == 0 && !out.interchangeable.empty()) {
      out.rejected.push_back("the groups of interchangeable parts: with them " + v.why);
      out.interchangeable.clear();
      continue;
    }
    out.unresolved.push_back(v.why);
    // Where to look: the parts a greedy disassembly of the flat product
    // cannot separate, unless it shows that the product does come apart.
    if (p.hasGeometry && p.subassemblies.empty()) {
      const GreedyDisassembly greedy = greedyDisassembly(analysis);
      if (greedy.outcome != GreedyDisassembly::Apart && greedy.stuck.any())
        out.unresolved.push_back(std::string(greedy.outcome == GreedyDisassembly::Stuck
                                                 ? "every order of taking off what can leave ends at a set no split separates; the first is "
                                                 : "taking off what can leave, one part or group at a time, first stops at ") +
                                 p.partSetName(greedy.stuck) + ": " + greedy.why);
    }
    break;
  }
  std::stable_sort(out.subassemblies.begin(), out.subassemblies.end(), [](const ProposedSet& a, const ProposedSet& b) {
    return a.set.parts.count() > b.set.parts.count();
  });
  nameSubassemblies(p, out.subassemblies);
  return out;
}

}  // namespace asmplan
