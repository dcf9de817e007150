#include "core/io/BlockingJson.hpp"

#include "core/io/GraphJson.hpp"

namespace asmplan {

nlohmann::ordered_json blockingJson(const Product& p, const DirectionSet& set, const DirectionalBlocking& b,
                                    const std::vector<Eigen::Vector3d>& wanted,
                                    const std::vector<std::pair<int, int>>& interlocked) {
  nlohmann::ordered_json j;
  j["product"] = p.name;
  j["contact_tolerance"] = p.contactTolerance;
  nlohmann::ordered_json ds = nlohmann::ordered_json::array();
  for (const auto& v : wanted) {
    const int d = set.find(v.normalized());
    nlohmann::ordered_json entry;
    entry["name"] = set.names[static_cast<std::size_t>(d)];
    entry["vector"] = nlohmann::ordered_json::parse(vectorJson(set.vectors[static_cast<std::size_t>(d)]));
    nlohmann::ordered_json by = nlohmann::ordered_json::object();
    for (int i = 0; i < p.partCount(); ++i) {
      nlohmann::ordered_json names = nlohmann::ordered_json::array();
      b.blockers(d, i).forEach([&](int k) { names.push_back(p.parts[static_cast<std::size_t>(k)].name); });
      by[p.parts[static_cast<std::size_t>(i)].name] = names;
    }
    entry["blocked_by"] = by;
    ds.push_back(entry);
  }
  j["directions"] = ds;
  nlohmann::ordered_json ov = nlohmann::ordered_json::array();
  for (auto [i, k] : b.overlaps())
    ov.push_back({p.parts[static_cast<std::size_t>(i)].name, p.parts[static_cast<std::size_t>(k)].name});
  j["overlaps"] = ov;
  nlohmann::ordered_json sh = nlohmann::ordered_json::array();
  for (const auto& o : b.shallowOverlaps())
    sh.push_back({{"parts", {p.parts[static_cast<std::size_t>(o.a)].name, p.parts[static_cast<std::size_t>(o.b)].name}},
                  {"depth", o.depth}});
  j["shallow_overlaps"] = sh;
  nlohmann::ordered_json fits = nlohmann::ordered_json::array();
  for (const auto& f : b.fits())
    fits.push_back({{"parts", {p.parts[static_cast<std::size_t>(f.a)].name, p.parts[static_cast<std::size_t>(f.b)].name}},
                    {"inside", p.parts[static_cast<std::size_t>(f.inner)].name},
                    {"depth", f.depth}});
  j["fits"] = fits;
  nlohmann::ordered_json ign = nlohmann::ordered_json::array();
  for (auto [i, k] : b.ignoredOverlaps())
    ign.push_back({p.parts[static_cast<std::size_t>(i)].name, p.parts[static_cast<std::size_t>(k)].name});
  j["ignored_overlaps"] = ign;
  nlohmann::ordered_json il = nlohmann::ordered_json::array();
  for (auto [i, k] : interlocked)
    il.push_back({p.parts[static_cast<std::size_t>(i)].name, p.parts[static_cast<std::size_t>(k)].name});
  j["interlocks"] = il;
  return j;
}

}  // namespace asmplan
