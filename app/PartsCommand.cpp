// asmplan parts PRODUCT [--json]: the product's parts, as every other
// command names them, each with its mesh and the parts it is liaised with,
// and the declared subassemblies and groups they belong to.
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/ProductArgument.hpp"
#include "core/model/Joint.hpp"

namespace asmplan::app {

namespace {

struct PartsOptions {
  ProductArgument product;
  bool json = false;
};

struct PartLine {
  std::vector<std::string> partners;  // "receptacle (rigid, screw)"
  std::vector<std::string> declared;  // subassemblies and groups that hold it
};

std::vector<PartLine> partLines(const Product& p) {
  std::vector<PartLine> lines(p.parts.size());
  for (const auto& l : p.liaisons) {
    const std::string how = " (" + std::string(jointTypeName(l.joint.type)) + ", " + p.operations[l.operation].name + ")";
    lines[l.a].partners.push_back(p.parts[l.b].name + how);
    lines[l.b].partners.push_back(p.parts[l.a].name + how);
  }
  for (const auto& s : p.subassemblies)
    s.parts.forEach([&](int i) { lines[i].declared.push_back("subassembly " + s.name); });
  for (const auto& s : p.interchangeable)
    s.parts.forEach([&](int i) { lines[i].declared.push_back("group " + s.name); });
  return lines;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

Command addPartsCommand(CLI::App& app) {
  auto opts = std::make_shared<PartsOptions>();
  CLI::App* sub = app.add_subcommand("parts", "list the product's parts: names, meshes and liaisons");
  opts->product.addTo(sub);
  sub->add_flag("--json", opts->json, "print the list as JSON");
  return {sub, [opts]() -> int {
            const Product p = opts->product.loadProductOnly();
            const std::vector<PartLine> lines = partLines(p);
            if (opts->json) {
              nlohmann::ordered_json parts = nlohmann::ordered_json::array();
              for (std::size_t i = 0; i < p.parts.size(); ++i) {
                nlohmann::ordered_json j{{"name", p.parts[i].name}, {"liaisons", lines[i].partners}};
                if (!p.parts[i].meshFile.empty()) j["mesh"] = p.parts[i].meshFile;
                if (p.parts[i].mesh) j["triangles"] = p.parts[i].mesh->triangles.size();
                if (!lines[i].declared.empty()) j["in"] = lines[i].declared;
                parts.push_back(std::move(j));
              }
              std::cout << nlohmann::ordered_json{{"product", p.name}, {"parts", parts}}.dump(2) << "\n";
              return kOk;
            }
            std::cout << p.name << ": " << p.parts.size() << (p.parts.size() == 1 ? " part" : " parts") << "\n";
            for (std::size_t i = 0; i < p.parts.size(); ++i) {
              const Part& part = p.parts[i];
              std::cout << "  " << part.name;
              if (!part.meshFile.empty()) {
                std::cout << "  " << part.meshFile;
                if (part.mesh) std::cout << " (" << part.mesh->triangles.size() << " triangles)";
              }
              std::cout << "\n    liaisons: " << (lines[i].partners.empty() ? "none" : joined(lines[i].partners))
                        << "\n";
              if (!lines[i].declared.empty()) std::cout << "    in: " << joined(lines[i].declared) << "\n";
            }
            return kOk;
          }};
}

}  // namespace asmplan::app
