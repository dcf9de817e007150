#include "core/io/ExplanationJson.hpp"

#include "core/io/GraphJson.hpp"

namespace asmplan {

nlohmann::ordered_json explanationJson(const ProductAnalysis& a, const SplitExplanation& e) {
  const Product& p = a.product();
  const DirectionSet& dirs = a.directions();
  auto names = [&](const PartSet& s) {
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    s.forEach([&](int i) { arr.push_back(p.parts[i].name); });
    return arr;
  };
  nlohmann::ordered_json j;
  j["product"] = p.name;
  j["split"] = p.partSetName(e.first) + "|" + p.partSetName(e.second);
  j["sides"] = {{{"parts", names(e.first)}, {"connected", e.firstConnected}, {"stable", e.firstStable}, {"unstable", e.firstUnstable}},
                {{"parts", names(e.second)}, {"connected", e.secondConnected}, {"stable", e.secondStable}, {"unstable", e.secondUnstable}}};
  j["geometric"] = e.geometric;
  nlohmann::ordered_json ds = nlohmann::ordered_json::array();
  for (const auto& v : e.directions) {
    nlohmann::ordered_json d;
    d["name"] = dirs.names[v.direction];
    d["vector"] = nlohmann::ordered_json::parse(vectorJson(dirs.vectors[v.direction]));
    d["free"] = v.free;
    nlohmann::ordered_json blocks = nlohmann::ordered_json::array();
    for (auto [i, k] : v.blocks) blocks.push_back({{"part", p.parts[i].name}, {"blocked_by", p.parts[k].name}});
    d["blocks"] = blocks;
    ds.push_back(d);
  }
  j["directions"] = ds;
  nlohmann::ordered_json ov = nlohmann::ordered_json::array();
  for (auto [i, k] : e.overlaps) ov.push_back({p.parts[i].name, p.parts[k].name});
  j["overlaps"] = ov;
  if (e.override) j["override"] = {{"feasible", e.override->feasible}, {"reason", e.override->reason}};
  else j["override"] = nullptr;
  j["feasible"] = e.feasible;
  return j;
}

}  // namespace asmplan
