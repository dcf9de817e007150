#include "core/scheduling/PrecedenceDiagram.hpp"

#include <algorithm>
#include <functional>
#include <map>

#include "core/support/InputError.hpp"
#include "core/model/PartSetSyntax.hpp"

namespace asmplan {

namespace {

std::string liaisonName(const Product& p, int l) {
  return p.parts[p.liaisons[l].a].name + "-" + p.parts[p.liaisons[l].b].name;
}

int findLiaison(const Product& p, int a, int b) {
  for (std::size_t l = 0; l < p.liaisons.size(); ++l) {
    const auto& li = p.liaisons[l];
    if ((li.a == a && li.b == b) || (li.a == b && li.b == a)) return static_cast<int>(l);
  }
  return -1;
}

// "a-b": the '-' may also occur inside part names, so every cut is tried.
int parseLiaison(const Product& p, const std::string& text, const std::string& source, const std::string& place) {
  if (text.empty()) throw InputError(source, place, "empty liaison (write it as partA-partB)");
  std::vector<int> found;
  bool namedPair = false;
  for (std::size_t cut = text.find('-'); cut != std::string::npos; cut = text.find('-', cut + 1)) {
    const int a = p.partIndex(text.substr(0, cut)), b = p.partIndex(text.substr(cut + 1));
    if (a < 0 || b < 0) continue;
    namedPair = true;
    if (const int l = findLiaison(p, a, b); l >= 0) found.push_back(l);
  }
  if (found.size() == 1) return found[0];
  if (found.size() > 1)
    throw InputError(source, place, "\"" + text + "\" can be read as more than one liaison");
  if (namedPair) throw InputError(source, place, "unknown liaison \"" + text + "\": the product has no liaison between these parts");
  throw InputError(source, place,
                   "unknown liaison \"" + text + "\": write it as partA-partB with two part names of the product");
}

}  // namespace

PrecedenceDiagram parsePrecedenceDiagram(const Product& p, const std::string& text, const std::string& source) {
  PrecedenceDiagram d;
  std::map<int, int> index;  // liaison -> diagram index
  auto node = [&](int l) {
    auto [it, fresh] = index.emplace(l, static_cast<int>(d.liaisons.size()));
    if (fresh) {
      d.liaisons.push_back(l);
      d.before.emplace_back();
    }
    return it->second;
  };
  std::vector<std::string> statements = splitTrimmed(text, ';');
  if (statements.size() > 1 && statements.back().empty()) statements.pop_back();
  for (std::size_t k = 0; k < statements.size(); ++k) {
    const std::string place = "statement " + std::to_string(k + 1) + " \"" + statements[k] + "\"";
    if (statements[k].empty()) throw InputError(source, place, "empty statement (statements are separated by ';')");
    int previous = -1;
    for (const auto& item : splitTrimmed(statements[k], '<')) {
      const int i = node(parseLiaison(p, item, source, place));
      if (previous == i) throw InputError(source, place, "\"" + item + "\" cannot precede itself");
      if (previous >= 0 && std::find(d.before[i].begin(), d.before[i].end(), previous) == d.before[i].end())
        d.before[i].push_back(previous);
      previous = i;
    }
  }
  // A cycle makes every liaison on it wait for itself.
  std::vector<int> state(d.liaisons.size(), 0), stack;
  std::function<void(int)> visit = [&](int i) {
    state[i] = 1;
    stack.push_back(i);
    for (int j : d.before[i]) {
      if (state[j] == 1) {
        // The stack walks from each liaison to one that precedes it.
        const auto from = std::find(stack.begin(), stack.end(), j);
        std::string cycle = liaisonName(p, d.liaisons[j]);
        for (auto it = stack.end(); it != from + 1;) cycle += " < " + liaisonName(p, d.liaisons[*--it]);
        throw InputError(source, "\"" + text + "\"",
                         "the precedence diagram has a cycle: " + cycle + " < " + liaisonName(p, d.liaisons[j]));
      }
      if (state[j] == 0) visit(j);
    }
    stack.pop_back();
    state[i] = 2;
  };
  for (std::size_t i = 0; i < d.liaisons.size(); ++i)
    if (state[i] == 0) visit(static_cast<int>(i));
  return d;
}

PrecedenceDiagram diagramOfTree(const AndOrGraph& g, const Product& p, const Plan& plan) {
  PrecedenceDiagram d;
  std::map<std::uint32_t, int> madeBy;  // node -> diagram index of the hyperarc that made it
  for (const auto& step : plan.steps) {  // children before parents
    const std::uint32_t h = step.hyperarc;
    const auto kids = g.arcChildren(h);
    const PartSet parent = g.nodeParts(g.arcParent(h));
    int rep = -1;
    for (std::size_t l = 0; l < p.liaisons.size() && rep < 0; ++l) {
      const auto& li = p.liaisons[l];
      if (!parent.test(li.a) || !parent.test(li.b)) continue;
      for (std::uint32_t c : kids)
        if (const PartSet s = g.nodeParts(c); s.test(li.a)) {
          if (!s.test(li.b)) rep = static_cast<int>(l);  // joined by this hyperarc
          break;
        }
    }
    const int i = static_cast<int>(d.liaisons.size());
    d.liaisons.push_back(rep);
    d.before.emplace_back();
    for (std::uint32_t c : kids)
      if (auto it = madeBy.find(c); it != madeBy.end()) d.before[i].push_back(it->second);
    madeBy[g.arcParent(h)] = i;
  }
  return d;
}

std::string precedenceDiagramText(const Product& p, const PrecedenceDiagram& d) {
  std::string out;
  std::vector<bool> mentioned(d.liaisons.size(), false);
  for (std::size_t i = 0; i < d.liaisons.size(); ++i)
    for (int j : d.before[i]) {
      out += (out.empty() ? "" : "; ") + liaisonName(p, d.liaisons[j]) + " < " + liaisonName(p, d.liaisons[i]);
      mentioned[i] = mentioned[j] = true;
    }
  for (std::size_t i = 0; i < d.liaisons.size(); ++i)
    if (!mentioned[i]) out += (out.empty() ? "" : "; ") + liaisonName(p, d.liaisons[i]);
  return out;
}

PrecedenceRule::PrecedenceRule(const AndOrGraph& g, const Product& p, PrecedenceDiagram d) : g_(g), d_(std::move(d)) {
  const std::size_t n = d_.liaisons.size(), words = (n + 63) / 64;
  for (int l : d_.liaisons) ends_.emplace_back(p.liaisons[l].a, p.liaisons[l].b);
  preds_.assign(n, std::vector<std::uint64_t>(words, 0));
  // The diagram is acyclic, so a memoised depth-first closure terminates.
  std::vector<bool> done(n, false);
  std::function<void(std::size_t)> close = [&](std::size_t i) {
    if (done[i]) return;
    for (int j : d_.before[i]) {
      close(j);
      preds_[i][j / 64] |= std::uint64_t{1} << (j % 64);
      for (std::size_t w = 0; w < words; ++w) preds_[i][w] |= preds_[j][w];
    }
    done[i] = true;
  };
  for (std::size_t i = 0; i < n; ++i) close(i);
}

bool PrecedenceRule::allows(std::uint32_t h, std::span<const std::uint32_t> blocks, std::uint32_t) const {
  const auto kids = g_.arcChildren(h);
  PartSet sets[16];
  const std::size_t k = std::min<std::size_t>(kids.size(), 16);
  for (std::size_t c = 0; c < k; ++c) sets[c] = g_.nodeParts(kids[c]);
  int fresh = -1;
  for (std::size_t i = 0; i < ends_.size(); ++i) {
    const auto [a, b] = ends_[i];
    int ca = -1, cb = -1;
    for (std::size_t c = 0; c < k; ++c) {
      if (sets[c].test(a)) ca = static_cast<int>(c);
      if (sets[c].test(b)) cb = static_cast<int>(c);
    }
    if (ca < 0 || cb < 0 || ca == cb) continue;  // not established by this mate
    if (fresh >= 0) return false;                 // a second new diagram liaison
    fresh = static_cast<int>(i);
  }
  if (fresh < 0) return false;
  const auto& need = preds_[fresh];
  for (std::size_t j = 0; j < ends_.size(); ++j) {
    if (!((need[j / 64] >> (j % 64)) & 1)) continue;
    const auto [a, b] = ends_[j];
    bool established = false;
    for (std::uint32_t blk : blocks) {
      const PartSet s = g_.nodeParts(blk);
      if (s.test(a)) {
        established = s.test(b);
        break;
      }
    }
    if (!established) return false;
  }
  return true;
}

}  // namespace asmplan
