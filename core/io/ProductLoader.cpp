#include "core/io/ProductLoader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "core/support/FileKinds.hpp"
#include "core/model/Hierarchy.hpp"
#include "core/support/InputError.hpp"
#include "core/support/JsonReader.hpp"
#include "core/support/Remedy.hpp"
#include "core/io/PoseJson.hpp"
#include "core/mesh/MeshLoader.hpp"
#include "core/mesh/MeshQuality.hpp"
#include "core/model/PartSetSyntax.hpp"

namespace asmplan {

namespace fs = std::filesystem;

std::vector<Operation> defaultOperations() {
  return {{"screw", 4, 4}, {"insert", 2, 2}, {"place", 1, 1}};
}

namespace {

constexpr long long kMaxComplexity = 1000000;

Eigen::Vector3d toVec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

Eigen::Vector3d unitVector(const JsonReader& r) {
  const Eigen::Vector3d v = toVec(r.vec3());
  const double n = v.norm();
  if (!(n > 1e-12)) r.fail("the direction vector is zero");
  if (!std::isfinite(n)) r.fail("the direction vector is too long");
  return v / n;
}

std::array<float, 3> parseColour(const JsonReader& r) {
  if (r.value().is_string()) {
    const std::string s = r.string();
    auto hex = [](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      return -1;
    };
    bool ok = s.size() == 7 && s[0] == '#';
    std::array<float, 3> c{};
    for (int k = 0; ok && k < 3; ++k) {
      const int hi = hex(s[1 + 2 * k]), lo = hex(s[2 + 2 * k]);
      ok = hi >= 0 && lo >= 0;
      c[k] = static_cast<float>(hi * 16 + lo) / 255.0f;
    }
    if (!ok) r.fail("a colour is \"#rrggbb\" or [r, g, b] in 0..1, got \"" + s + "\"");
    return c;
  }
  const auto v = r.vec3();
  for (int k = 0; k < 3; ++k)
    if (v[k] < 0.0 || v[k] > 1.0) r.at(k).fail("colour components lie in 0..1");
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}


Joint parseJoint(const JsonReader& r) {
  r.requireObject();
  const auto typeField = r.field("type");
  const auto type = parseJointType(typeField.string());
  if (!type)
    typeField.fail("unknown joint type \"" + typeField.string() +
                   "\" (expected rigid, cylindrical, revolute, prismatic, spherical or planar)");
  Joint j;
  j.type = *type;
  switch (j.type) {
    case JointType::Rigid: r.onlyKeys({"type"}); break;
    case JointType::Cylindrical:
    case JointType::Revolute:
      r.onlyKeys({"type", "axis", "point"});
      j.axis = unitVector(r.field("axis"));
      j.point = toVec(r.field("point").vec3());
      break;
    case JointType::Prismatic:
      r.onlyKeys({"type", "axis"});
      j.axis = unitVector(r.field("axis"));
      break;
    case JointType::Spherical:
      r.onlyKeys({"type", "centre"});
      j.point = toVec(r.field("centre").vec3());
      break;
    case JointType::Planar:
      r.onlyKeys({"type", "normal"});
      j.axis = unitVector(r.field("normal"));
      break;
  }
  return j;
}

void parseOperationTable(const JsonReader& r, std::vector<Operation>& ops, bool disassembly) {
  r.requireObject();
  for (auto it = r.value().begin(); it != r.value().end(); ++it) {
    const JsonReader v = r.field(it.key());
    if (it.key().empty()) v.fail("an operation name must not be empty");
    const int c = static_cast<int>(v.integer(0, kMaxComplexity));
    auto found = std::find_if(ops.begin(), ops.end(), [&](const Operation& o) { return o.name == it.key(); });
    if (disassembly) {
      if (found == ops.end())
        v.fail("unknown operation \"" + it.key() + "\" (disassembly weights apply to the operations table)");
      found->disassemblyComplexity = c;
    } else if (found == ops.end()) {
      ops.push_back({it.key(), c, c});
    } else {
      found->complexity = c;
      found->disassemblyComplexity = c;
    }
  }
}

double defaultTolerance(const std::string& units) {
  // 0.1 mm, the tolerance that zero-clearance fits of meshed CAD parts need.
  if (units == "mm") return 0.1;
  if (units == "cm") return 0.01;
  if (units == "m") return 0.0001;
  return 0.004;  // in
}

// "subassemblies" or "interchangeable": [{"name": ..., "parts": [names]}],
// each checked by `problem` against the ones before it.
void parseNamedSets(const JsonReader& root, std::string_view key, const Product& p, std::vector<NamedPartSet>& out,
                    std::string (*problem)(const Product&, std::size_t)) {
  const auto list = root.optionalField(key);
  if (!list) return;
  for (std::size_t k = 0; k < list->arraySize(); ++k) {
    const auto e = list->at(k);
    e.onlyKeys({"name", "parts", "detected"});
    if (auto d = e.optionalField("detected")) d->onlyKeys({"guess", "review"});
    NamedPartSet s;
    s.name = e.field("name").string();
    const auto pf = e.field("parts");
    for (std::size_t j = 0; j < pf.arraySize(); ++j) {
      const auto nm = pf.at(j);
      const int i = p.partIndex(nm.string());
      if (i < 0) nm.fail("unknown part \"" + nm.string() + "\"" + p.partNameHint(nm.string()));
      if (s.parts.test(i)) nm.fail("part \"" + nm.string() + "\" is listed twice");
      s.parts.set(i);
    }
    out.push_back(std::move(s));
    if (const std::string why = problem(p, out.size() - 1); !why.empty()) e.fail(why);
  }
}

// "a mesh file" or "a CAD file" when the extension says the file is one.
std::string notAProduct(const fs::path& file) {
  if (isMeshFileName(file)) return "a mesh file";
  if (isCadFileName(file)) return "a CAD file";
  return "";
}

// For a folder without product.json that holds meshes or a manifest: how to
// make a product of it.
std::string meshFolderHint(const std::string& folder) {
  std::error_code ec;
  bool meshes = fs::exists(fs::path(folder) / "manifest.json", ec);
  for (auto it = fs::directory_iterator(folder, ec); !ec && !meshes && it != fs::directory_iterator(); it.increment(ec))
    meshes = notAProduct(it->path()) == "a mesh file";
  if (!meshes) return "";
  return ": it holds meshes" + remedyClause(Remedy::ImportMeshes, ", of which ", " makes a product", folder);
}

}  // namespace

Product loadProduct(const std::string& path, const LoadOptions& options) {
  std::error_code ec;
  fs::path file = path;
  const bool folder = fs::is_directory(file, ec);
  if (folder) file /= "product.json";
  const std::string fname = file.string();
  if (folder && fs::is_directory(file, ec)) throw InputError(fname, "", "is a folder, not a product file");
  if (!fs::exists(file, ec)) {
    if (folder) throw InputError(path, "", "the folder has no product.json" + meshFolderHint(path));
    throw InputError(fname, "", "no such file or folder");
  }
  if (const std::string kind = notAProduct(file); !kind.empty())
    throw InputError(fname, "",
                     "is " + kind + ", not a product" + remedyClause(Remedy::ImportMeshes, ": ", " makes a product of it", fname));
  const nlohmann::json doc = parseJsonFile(fname);
  const JsonReader root(doc, fname);
  root.onlyKeys({"name", "units", "contact_tolerance", "parts", "liaisons", "operations", "disassembly",
                 "directions", "leaves", "unstable", "stability", "splits", "subassemblies", "interchangeable",
                 "format"});

  Product p;
  p.sourceFile = fname;
  if (auto f = root.optionalField("format")) {
    if (f->string() != "asmplan-product/1")
      f->fail("unsupported format \"" + f->string() + "\" (this asmplan reads asmplan-product/1)");
  }
  const auto nameField = root.field("name");
  p.name = nameField.string();
  if (p.name.empty()) nameField.fail("the product name must not be empty");
  if (auto u = root.optionalField("units")) {
    p.units = u->string();
    if (p.units != "mm" && p.units != "cm" && p.units != "m" && p.units != "in")
      u->fail("unknown units \"" + p.units + "\" (expected mm, cm, m or in)");
  }
  p.contactTolerance = defaultTolerance(p.units);
  if (auto t = root.optionalField("contact_tolerance")) {
    p.contactTolerance = t->number();
    if (p.contactTolerance < 0) t->fail("the contact tolerance must not be negative");
  }

  // Parts.
  const auto parts = root.field("parts");
  const std::size_t n = parts.arraySize();
  if (n == 0) parts.fail("a product needs at least one part");
  if (n > static_cast<std::size_t>(kMaxParts))
    parts.fail("a product has at most " + std::to_string(kMaxParts) + " parts, this one has " + std::to_string(n));
  const fs::path base = file.parent_path();
  std::map<std::string, int> index;
  struct LoadedMesh {
    std::shared_ptr<const TriangleMesh> mesh;
    std::string note;  // orientAndCheck's
  };
  std::map<std::string, LoadedMesh> meshes;  // by path
  for (std::size_t i = 0; i < n; ++i) {
    const auto pr = parts.at(i);
    pr.onlyKeys({"name", "mesh", "pose", "colour"});
    Part part;
    const auto nf = pr.field("name");
    part.name = nf.string();
    if (part.name.empty()) nf.fail("a part name must not be empty");
    if (part.name.find_first_of("+|,") != std::string::npos)
      nf.fail("a part name must not contain '+', '|' or ',' (they separate names on the command line)");
    if (auto [it, fresh] = index.emplace(part.name, static_cast<int>(i)); !fresh)
      nf.fail("duplicate part name \"" + part.name + "\" (also parts[" + std::to_string(it->second) + "])");
    const auto mf = pr.field("mesh");
    part.meshFile = mf.string();
    if (part.meshFile.empty()) mf.fail("the mesh path must not be empty");
    part.meshPath = (base / part.meshFile).lexically_normal().string();
    if (auto pose = pr.optionalField("pose")) part.pose = parsePose(*pose);
    if (auto c = pr.optionalField("colour")) part.colour = parseColour(*c);
    if (options.loadMeshes) {
      // Parts that name the same file (a product's screws, say) share one
      // loaded mesh; each part still gets its own warning.
      auto [loaded, fresh] = meshes.try_emplace(part.meshPath);
      if (fresh) {
        try {
          TriangleMesh mesh = loadMesh(part.meshPath);
          loaded->second.note = orientAndCheck(mesh);
          loaded->second.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
        } catch (const InputError& e) {
          mf.fail("mesh \"" + part.meshFile + "\": " + e.reason());
        }
      }
      if (!loaded->second.note.empty())
        p.warnings.push_back(fname + ": parts[" + std::to_string(i) + "].mesh: mesh \"" + part.meshFile + "\": " +
                             loaded->second.note);
      part.mesh = loaded->second.mesh;
    }
    p.parts.push_back(std::move(part));
  }

  // Operations (before liaisons, which refer to them).
  p.operations = defaultOperations();
  if (auto ops = root.optionalField("operations")) parseOperationTable(*ops, p.operations, false);
  if (auto dis = root.optionalField("disassembly")) {
    dis->onlyKeys({"operations"});
    parseOperationTable(dis->field("operations"), p.operations, true);
    p.hasDisassemblyWeights = true;
  }

  // Liaisons.
  if (auto ls = root.optionalField("liaisons")) {
    std::map<std::pair<int, int>, std::size_t> seen;
    for (std::size_t k = 0; k < ls->arraySize(); ++k) {
      const auto lr = ls->at(k);
      lr.onlyKeys({"parts", "joint", "operation", "fit", "overlap", "leaves", "seat", "detected"});
      if (auto d = lr.optionalField("detected")) d->onlyKeys({"guess", "review"});  // what import guessed, for the reader
      const auto pf = lr.field("parts");
      if (pf.arraySize() != 2) pf.fail("a liaison joins exactly two parts");
      int ends[2];
      for (int e = 0; e < 2; ++e) {
        const auto nm = pf.at(e);
        const std::string s = nm.string();
        auto it = index.find(s);
        if (it == index.end()) nm.fail("unknown part \"" + s + "\"" + p.partNameHint(s));
        ends[e] = it->second;
      }
      if (ends[0] == ends[1]) pf.fail("a liaison of part \"" + p.parts[ends[0]].name + "\" with itself");
      const auto key = std::minmax(ends[0], ends[1]);
      if (auto [it, fresh] = seen.emplace(key, k); !fresh)
        pf.fail("duplicate liaison between \"" + p.parts[ends[0]].name + "\" and \"" + p.parts[ends[1]].name +
                "\" (also liaisons[" + std::to_string(it->second) + "])");
      Liaison l;
      l.a = ends[0];
      l.b = ends[1];
      l.joint = parseJoint(lr.field("joint"));
      const auto of = lr.field("operation");
      const std::string op = of.string();
      auto found = std::find_if(p.operations.begin(), p.operations.end(),
                                [&](const Operation& o) { return o.name == op; });
      if (found == p.operations.end()) {
        std::string known;
        for (const auto& o : p.operations) known += (known.empty() ? "" : ", ") + o.name;
        of.fail("unknown operation \"" + op + "\" (known: " + known + "; add it to \"operations\")");
      }
      l.operation = static_cast<int>(found - p.operations.begin());
      if (auto f = lr.optionalField("fit")) {
        f->requireObject();
        f->onlyKeys({"axis", "point", "inside"});
        LiaisonFit fit;
        fit.axis = unitVector(f->field("axis"));
        fit.point = toVec(f->field("point").vec3());
        if (auto in = f->optionalField("inside")) {
          const std::string s = in->string();
          auto it = index.find(s);
          if (it == index.end() || (it->second != l.a && it->second != l.b))
            in->fail("\"" + s + "\" is not one of the liaison's two parts");
          fit.inside = it->second;
        }
        l.fit = fit;
        l.hasFit = true;
      }
      if (auto o = lr.optionalField("overlap")) {
        if (o->string() != "ignore") o->fail("the only value is \"ignore\" (the meshes overlap by a modelling error)");
        if (l.hasFit) o->fail("a liaison is a \"fit\" or has its \"overlap\" ignored, not both");
        l.overlapIgnored = true;
      }
      if (auto s = lr.optionalField("seat")) {
        l.seat = s->boolean();
        if (l.seat && l.joint.type != JointType::Rigid) s->fail("a seat is a fastener's rigid liaison: its joint must be rigid");
      }
      if (auto v = lr.optionalField("leaves")) {
        v->requireObject();
        v->onlyKeys({"part", "along"});
        const auto part = v->field("part");
        const std::string s = part.string();
        auto it = index.find(s);
        if (it == index.end() || (it->second != l.a && it->second != l.b))
          part.fail("\"" + s + "\" is not one of the liaison's two parts");
        if (l.overlapIgnored) v->fail("a liaison whose \"overlap\" is ignored never blocks: it needs no \"leaves\"");
        l.hasLeaves = true;
        l.leavesPart = it->second;
        l.leavesAlong = unitVector(v->field("along"));
      }
      p.liaisons.push_back(std::move(l));
    }
  }

  if (auto ds = root.optionalField("directions")) {
    for (std::size_t k = 0; k < ds->arraySize(); ++k) p.extraDirections.push_back(unitVector(ds->at(k)));
  }

  if (auto ws = root.optionalField("leaves")) {
    for (std::size_t k = 0; k < ws->arraySize(); ++k) {
      const auto w = ws->at(k);
      w.requireObject();
      w.onlyKeys({"part", "from", "along"});
      Product::WayOut way;
      for (const char* key : {"part", "from"}) {
        const auto f = w.field(key);
        const std::string name = f.string();
        const auto it = index.find(name);
        if (it == index.end()) f.fail("unknown part \"" + name + "\"" + p.partNameHint(name));
        (std::string(key) == "part" ? way.part : way.from) = it->second;
      }
      if (way.part == way.from) w.fail("a part cannot leave itself: \"part\" and \"from\" name the same part");
      if (p.liaisonBetween(way.part, way.from))
        w.fail("the two parts share a liaison: give \"leaves\": {\"part\", \"along\"} in that liaison instead");
      way.along = unitVector(w.field("along"));
      p.waysOut.push_back(way);
    }
  }

  if (auto us = root.optionalField("unstable")) {
    for (std::size_t k = 0; k < us->arraySize(); ++k) {
      const auto ur = us->at(k);
      const PartSet s = parsePartSet(p, ur.string(), fname, ur.path());
      if (s.count() < 2) ur.fail("a single part is always stable; list subassemblies of two or more parts");
      p.unstable.push_back(s);
    }
  }

  if (auto st = root.optionalField("stability")) {
    st->requireObject();
    st->onlyKeys({"gravity", "base", "detected"});
    if (auto d = st->optionalField("detected")) d->onlyKeys({"guess", "review"});  // what import guessed, for the reader
    p.hasGravity = true;
    p.gravity = unitVector(st->field("gravity"));
    if (auto b = st->optionalField("base")) {
      const std::string s = b->string();
      auto it = index.find(s);
      if (it == index.end()) b->fail("unknown part \"" + s + "\"" + p.partNameHint(s));
      p.base = it->second;
    }
  }

  if (auto ss = root.optionalField("splits")) {
    for (std::size_t k = 0; k < ss->arraySize(); ++k) {
      const auto sr = ss->at(k);
      sr.onlyKeys({"split", "feasible", "reason", "direction"});
      const auto spf = sr.field("split");
      SplitOverride o;
      std::tie(o.first, o.second) = parseSplit(p, spf.string(), fname, spf.path());
      o.feasible = sr.field("feasible").boolean();
      const auto rf = sr.field("reason");
      o.reason = rf.string();
      if (o.reason.empty()) rf.fail("say why geometry is overridden");
      if (auto d = sr.optionalField("direction")) {
        if (!o.feasible) d->fail("a direction is only given for a split that is allowed");
        o.direction = unitVector(*d);
      }
      for (std::size_t j = 0; j < p.splitOverrides.size(); ++j) {
        const auto& q = p.splitOverrides[j];
        if ((q.first == o.first && q.second == o.second) || (q.first == o.second && q.second == o.first))
          spf.fail("this split is already overridden in splits[" + std::to_string(j) + "]");
      }
      p.splitOverrides.push_back(std::move(o));
    }
  }

  parseNamedSets(root, "subassemblies", p, p.subassemblies, subassemblyProblem);
  parseNamedSets(root, "interchangeable", p, p.interchangeable, interchangeableProblem);
  return p;
}

}  // namespace asmplan
