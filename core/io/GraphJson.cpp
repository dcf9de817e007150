#include "core/io/GraphJson.hpp"

#include <charconv>
#include <cmath>

namespace asmplan {

namespace {

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

std::string partList(const AndOrGraph& g, const PartSet& s) {
  std::string out = "[";
  bool first = true;
  s.forEach([&](int i) {
    out += first ? "" : ", ";
    out += quoted(g.partNames[i]);
    first = false;
  });
  return out + "]";
}

std::string setName(const AndOrGraph& g, const PartSet& s) {
  std::string out;
  s.forEach([&](int i) { out += (out.empty() ? "" : "+") + g.partNames[i]; });
  return out;
}

}  // namespace

std::string vectorJson(const Eigen::Vector3d& v) {
  std::string out = "[";
  for (int k = 0; k < 3; ++k) {
    double x = v[k];
    if (std::abs(x) < 1e-15) x = 0.0;
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, x);
    out += (k ? ", " : "") + std::string(buf, r.ptr);
  }
  return out + "]";
}

nlohmann::ordered_json countsJson(const GraphCounts& c) {
  nlohmann::ordered_json j;
  j["nodes"] = c.nodes;
  j["hyperarcs"] = c.hyperarcs;
  j["trees"] = c.trees.str();
  j["sequences"] = c.sequences.str();
  j["states"] = c.states.str();
  return j;
}

void writeGraphJson(std::ostream& out, const AndOrGraph& g, const GraphCounts& counts, const Product& product,
                    const StateGraph* states) {
  out << "{\n  \"product\": " << quoted(g.productName) << ",\n  \"parts\": [";
  for (int i = 0; i < g.partCount(); ++i) out << (i ? ", " : "") << quoted(g.partNames[i]);
  out << "],\n  \"nodes\": [";
  for (std::size_t n = 0; n < g.nodeCount(); ++n) {
    out << (n ? ",\n    " : "\n    ") << "{\"id\": " << n << ", \"parts\": " << partList(g, g.nodeParts(n))
        << ", \"dof\": " << g.nodeDof(n) << "}";
  }
  out << (g.nodeCount() ? "\n  ]" : "]") << ",\n  \"hyperarcs\": [";
  for (std::size_t n = 0, h = 0; n < g.nodeCount(); ++n) {
    for (; h < g.lastArc(n); ++h) {
      const auto kids = g.arcChildren(h);
      out << (h ? ",\n    " : "\n    ") << "{\"id\": " << h << ", \"parent\": " << n << ", \"children\": [";
      for (std::size_t k = 0; k < kids.size(); ++k) out << (k ? ", " : "") << kids[k];
      out << "], \"operation\": " << quoted(g.operationNames[g.arcOperation(h)]) << ", \"weight\": " << g.arcWeight(h)
          << ", \"direction\": ";
      const auto d = g.arcDirection(h);
      if (d == kNoDirection) out << "null";
      else out << vectorJson(g.directions[d]);
      out << ", \"moving\": " << kids[g.arcMovingChild(h)];
      if (g.arcMovesTogether(h)) out << ", \"moving_together\": true";
      if (!product.splitOverrides.empty() && kids.size() == 2) {
        const PartSet a = g.nodeParts(kids[0]), b = g.nodeParts(kids[1]);
        for (const auto& o : product.splitOverrides)
          if ((o.first == a && o.second == b) || (o.first == b && o.second == a))
            out << ", \"override\": " << quoted(o.reason);
      }
      out << "}";
    }
  }
  out << (g.hyperarcCount() ? "\n  ]" : "]");
  if (!product.splitOverrides.empty()) {
    out << ",\n  \"overrides\": [";
    for (std::size_t k = 0; k < product.splitOverrides.size(); ++k) {
      const auto& o = product.splitOverrides[k];
      out << (k ? ",\n    " : "\n    ") << "{\"split\": " << quoted(setName(g, o.first) + "|" + setName(g, o.second))
          << ", \"feasible\": " << (o.feasible ? "true" : "false") << ", \"reason\": " << quoted(o.reason) << "}";
    }
    out << "\n  ]";
  }
  if (states) {
    out << ",\n  \"state_graph\": {\n    \"configurations\": [";
    for (std::size_t i = 0; i < states->configurations.size(); ++i) {
      out << (i ? ",\n      [" : "\n      [");
      const auto& c = states->configurations[i];
      for (std::size_t k = 0; k < c.size(); ++k) out << (k ? ", " : "") << c[k];
      out << "]";
    }
    out << "\n    ],\n    \"edges\": [";
    for (std::size_t i = 0; i < states->edges.size(); ++i) {
      const auto& e = states->edges[i];
      out << (i ? ",\n      " : "\n      ") << "{\"from\": " << e.from << ", \"to\": " << e.to
          << ", \"hyperarc\": " << e.hyperarc << "}";
    }
    out << "\n    ]\n  }";
  }
  out << ",\n  \"counts\": " << countsJson(counts).dump() << "\n}\n";
}

}  // namespace asmplan
