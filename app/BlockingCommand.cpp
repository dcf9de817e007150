// asmplan blocking PRODUCT [--directions +x,-x,...] [--json]: the directional
// blocking relation (concepts §3), computed by the code the planner uses:
// for each direction d and each part i, the parts that block i when i
// translates along d to infinity.
#include <algorithm>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/ProductArgument.hpp"
#include "core/feasibility/DirectionalBlocking.hpp"
#include "core/feasibility/Directions.hpp"
#include "core/io/BlockingJson.hpp"
#include "core/io/GraphJson.hpp"
#include "core/support/InputError.hpp"
#include "core/feasibility/Interference.hpp"
#include "core/feasibility/Interlock.hpp"
#include "core/model/PartSetSyntax.hpp"

namespace asmplan::app {

namespace {

struct BlockingOptions {
  ProductArgument product;
  std::string directions;
  bool json = false;
};

// "+x,-z,(1,1,0)": axis names and vectors in parentheses, split on the
// commas outside parentheses.
std::vector<Eigen::Vector3d> parseDirections(const std::string& text) {
  std::vector<std::string> items;
  std::string cur;
  int depth = 0;
  for (char ch : text) {
    if (ch == '(') ++depth;
    if (ch == ')') --depth;
    if (ch == ',' && depth == 0) {
      items.push_back(trimmed(cur));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  items.push_back(trimmed(cur));
  std::vector<Eigen::Vector3d> out;
  for (const auto& item : items) {
    auto bad = [&](const std::string& why) { return InputError("--directions", "\"" + item + "\"", why); };
    if (item.size() == 2 && (item[0] == '+' || item[0] == '-') && item[1] >= 'x' && item[1] <= 'z') {
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      v[item[1] - 'x'] = item[0] == '+' ? 1 : -1;
      out.push_back(v);
      continue;
    }
    if (item.size() < 7 || item.front() != '(' || item.back() != ')')
      throw bad("expected +x, -x, +y, -y, +z, -z or a vector (x,y,z)");
    const auto numbers = splitTrimmed(item.substr(1, item.size() - 2), ',');
    if (numbers.size() != 3) throw bad("a vector needs three numbers");
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      std::size_t used = 0;
      try {
        v[k] = std::stod(numbers[static_cast<std::size_t>(k)], &used);
      } catch (...) {
        used = 0;
      }
      if (used == 0 || used != numbers[static_cast<std::size_t>(k)].size() || !std::isfinite(v[k]))
        throw bad("\"" + numbers[static_cast<std::size_t>(k)] + "\" is not a number");
    }
    if (v.norm() < 1e-12) throw bad("a zero vector has no direction");
    out.push_back(v.normalized());
  }
  return out;
}

}  // namespace

Command addBlockingCommand(CLI::App& app) {
  auto opts = std::make_shared<BlockingOptions>();
  CLI::App* sub = app.add_subcommand("blocking", "which parts block which, for each direction of translation");
  opts->product.addTo(sub);
  sub->add_option("--directions", opts->directions,
                  "the directions, e.g. \"+x,-x,(1,1,0)\" (default: the planner's candidate directions)");
  sub->add_flag("--json", opts->json, "print the relation as JSON");
  return {sub, [opts]() -> int {
            const Product p = opts->product.loadProductOnly();
            if (!p.hasGeometry)
              throw InputError(opts->product.synthetic.empty() ? p.sourceFile : "--synthetic", "",
                               "this product has no geometry: nothing blocks anything");
            // The requested directions, each with its opposite (the relation is
            // computed for both at once), in the order given.
            std::vector<Eigen::Vector3d> wanted;
            DirectionSet set;
            if (opts->directions.empty()) {
              set = candidateDirections(p);
              wanted = set.vectors;
            } else {
              wanted = parseDirections(opts->directions);
              for (const auto& v : wanted) set.add(v);
            }
            const DirectionalBlocking b = DirectionalBlocking::compute(p, set);
            // Interlocked pairs: only meaningful over the planner's own directions.
            const auto interlocked =
                opts->directions.empty() ? interlockedPairs(p, b) : std::vector<std::pair<int, int>>{};
            const nlohmann::ordered_json j = blockingJson(p, set, b, wanted, interlocked);
            const nlohmann::ordered_json& ds = j["directions"];
            if (opts->json) {
              std::cout << j.dump(2) << "\n";
              return kOk;
            }
            std::cout << "blocking in " << p.name << ": " << p.partCount() << " parts, " << wanted.size()
                      << " directions; surfaces within " << p.contactTolerance << " " << p.units
                      << " touch without blocking\n";
            for (const auto& entry : ds) {
              std::cout << entry["name"].get<std::string>() << ":\n";
              for (const auto& [part, names] : entry["blocked_by"].items()) {
                std::cout << "  " << part << ": ";
                if (names.empty()) std::cout << "free";
                else {
                  std::cout << "blocked by";
                  for (std::size_t k = 0; k < names.size(); ++k) std::cout << (k ? ", " : " ") << names[k].get<std::string>();
                }
                std::cout << "\n";
              }
            }
            for (auto [i, k] : b.overlaps()) std::cout << overlapAdvice(p, i, k) << "\n";
            for (auto [i, k] : interlocked) std::cout << inseparableAdvice(p, i, k, b) << "\n";
            for (const auto& f : b.fits())
              std::cout << p.parts[static_cast<std::size_t>(f.a)].name << " and " << p.parts[static_cast<std::size_t>(f.b)].name
                        << " interpenetrate as a fit (product.json \"fit\"): tested with "
                        << p.parts[static_cast<std::size_t>(f.inner)].name << " drawn in towards the axis by " << f.depth
                        << " " << p.units << "\n";
            for (auto [i, k] : b.ignoredOverlaps())
              std::cout << p.parts[static_cast<std::size_t>(i)].name << " and " << p.parts[static_cast<std::size_t>(k)].name
                        << " interpenetrate, ignored (product.json \"overlap\": \"ignore\"): they never block each other\n";
            for (const auto& o : b.shallowOverlaps())
              std::cout << p.parts[static_cast<std::size_t>(o.a)].name << " and " << p.parts[static_cast<std::size_t>(o.b)].name
                        << " interpenetrate by less than " << o.depth << " " << p.units
                        << " (modelled interference): tested as a zero-clearance fit\n";
            return kOk;
          }};
}

}  // namespace asmplan::app
