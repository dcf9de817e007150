#include "core/io/ProductImport.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <numeric>
#include <optional>
#include <iomanip>
#include <set>
#include <sstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/feasibility/DirectionalBlocking.hpp"
#include "core/mesh/FastenerDetection.hpp"
#include "core/support/FixedText.hpp"
#include "core/model/Hierarchy.hpp"
#include "core/support/FileKinds.hpp"
#include "core/support/InputError.hpp"
#include "core/search/GreedyDisassembly.hpp"
#include "core/feasibility/Interference.hpp"
#include "core/support/JsonReader.hpp"
#include "core/mesh/MeshErosion.hpp"
#include "core/mesh/MeshLoader.hpp"
#include "core/mesh/MeshQuality.hpp"
#include "core/mesh/MeshShape.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/io/PoseJson.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/mesh/RayHits.hpp"
#include "core/feasibility/Stability.hpp"

namespace asmplan {

namespace fs = std::filesystem;

namespace {

// Folders named for what they hold: the product is the folder above.
const std::set<std::string> kGenericFolderNames{"meshes", "mesh", "stl", "obj", "models", "parts"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Names may not hold the separators of the command line.
std::string partName(std::string s) {
  for (char& c : s)
    if (c == '+' || c == '|' || c == ',' || c == ' ') c = '_';
  return s;
}

struct Source {
  std::string name, units = "mm", file;  // file: what errors name
  bool unitGiven = false;                  // a CAD file's unit (converted to mm)
  std::vector<std::pair<std::string, std::string>> parts;  // name, mesh path ("" for the parts of one file)
  std::vector<TriangleMesh> inlineMeshes;                  // the parts of a multi-mesh file
  std::vector<std::string> places;                         // per part, in a manifest: "parts[k]"
  std::vector<Eigen::Isometry3d> poses;                    // per part, in a manifest: mesh frame -> assembled pose
  // From a CAD file: each part's colour and shape, and the assembly tree.
  std::vector<std::optional<std::array<float, 3>>> colours;
  std::vector<int> shapes;
  std::vector<CadSubassembly> tree;
  std::vector<std::string> warnings;
};

Source readSource(const std::string& source, const ImportOptions& o) {
  const fs::path path(source);
  if (!fs::exists(path)) throw InputError(source, "", "no such file or folder");
  Source s;
  fs::path manifest;
  if (fs::is_directory(path) && fs::exists(path / "manifest.json")) manifest = path / "manifest.json";
  else if (!fs::is_directory(path) && path.filename() == "manifest.json") manifest = path;
  if (!manifest.empty()) {
    s.file = manifest.string();
    const auto doc = parseJsonFile(s.file);
    if (!doc.is_object() || !doc.contains("parts") || !doc["parts"].is_array())
      throw InputError(s.file, "parts", "a manifest lists its parts in an array \"parts\"");
    s.name = manifest.parent_path().filename().string();
    if (doc.contains("product")) {
      if (!doc["product"].is_string() || doc["product"].get<std::string>().empty())
        throw InputError(s.file, "product", "the product's name is a non-empty string");
      s.name = doc["product"].get<std::string>();
    }
    if (doc.contains("units")) {
      s.units = doc["units"].is_string() ? doc["units"].get<std::string>() : "";
      if (s.units != "mm" && s.units != "cm" && s.units != "m" && s.units != "in")
        throw InputError(s.file, "units", "the units are \"mm\", \"cm\", \"m\" or \"in\"");
    }
    if (doc["parts"].empty()) throw InputError(s.file, "parts", "the manifest lists no parts");
    for (std::size_t k = 0; k < doc["parts"].size(); ++k) {
      const auto& part = doc["parts"][k];
      const std::string place = "parts[" + std::to_string(k) + "]";
      if (!part.is_object() || !part.contains("name") || !part["name"].is_string() || !part.contains("mesh") ||
          !part["mesh"].is_string())
        throw InputError(s.file, place, "a part needs a \"name\" and a \"mesh\" (strings)");
      s.parts.emplace_back(part["name"].get<std::string>(), (manifest.parent_path() / part["mesh"].get<std::string>()).string());
      s.places.push_back(place);
      s.poses.push_back(part.contains("pose") ? parsePose(JsonReader(part["pose"], s.file, place + ".pose"))
                                              : Eigen::Isometry3d::Identity());
    }
  } else if (fs::is_directory(path)) {
    s.file = path.string();
    // Named after the folder; a folder named for what it holds (meshes/,
    // stl/) is named after the one above it, the product's.
    fs::path folder = fs::absolute(path).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();
    s.name = folder.filename().string();
    if (kGenericFolderNames.count(lower(s.name)) && !folder.parent_path().filename().empty())
      s.name = folder.parent_path().filename().string();
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(path))
      if (e.is_regular_file() && isMeshFileName(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) s.parts.emplace_back(f.stem().string(), f.string());
  } else if (isCadFileName(path)) {
    // A STEP or IGES assembly: its leaf instances, placed, in mm.
    if (!o.readCad) throw InputError(source, "", "this asmplan reads no STEP or IGES files (built without Open CASCADE)");
    CadAssembly cad = o.readCad(source);
    s.file = path.string();
    s.name = cad.name;
    s.unitGiven = true;
    for (auto& part : cad.parts) {
      s.parts.emplace_back(part.name, "");
      s.inlineMeshes.push_back(std::move(part.mesh));
      s.colours.push_back(part.colour);
      s.shapes.push_back(part.shape);
    }
    s.tree = std::move(cad.subassemblies);
    for (const auto& w : cad.warnings) s.warnings.push_back(s.file + ": " + w);
  } else if (isMeshFileName(path)) {
    // One file holding every part (glTF nodes, OBJ groups, ...).
    s.file = path.string();
    s.name = path.stem().string();
    for (auto& [name, mesh] : loadMeshParts(s.file)) {
      s.parts.emplace_back(name, "");
      s.inlineMeshes.push_back(std::move(mesh));
    }
  } else {
    throw InputError(source, "", "give a folder of meshes (one part per file), a manifest.json, one multi-mesh file or a STEP or IGES file");
  }
  if (s.parts.empty()) throw InputError(s.file, "", "no meshes found (" + std::to_string(meshFormatCount()) + " formats: .stl, .obj, .ply, .gltf, ...)");
  if (s.parts.size() > 512) throw InputError(s.file, "", std::to_string(s.parts.size()) + " parts: a product has at most 512");
  s.places.resize(s.parts.size());
  std::map<std::string, std::string> seen;
  for (std::size_t k = 0; k < s.parts.size(); ++k) {
    auto& [name, mesh] = s.parts[k];
    name = partName(name);
    // In a manifest a part is its entry; otherwise its mesh file, or the one file.
    const bool listed = !s.places[k].empty();
    const std::string file = listed || mesh.empty() ? s.file : mesh;
    const std::string place = listed ? s.places[k] + ".name" : "";
    const std::string what = listed ? s.places[k] : file;
    if (name.empty()) throw InputError(file, place, "a part needs a name");
    if (auto [it, fresh] = seen.emplace(name, what); !fresh)
      throw InputError(file, place, "two parts would be named \"" + name + "\" (also " + it->second + ")");
  }
  return s;
}

int operationIndex(Product& p, const std::string& name, int complexity) {
  for (std::size_t k = 0; k < p.operations.size(); ++k)
    if (p.operations[k].name == name) return static_cast<int>(k);
  p.operations.push_back({name, complexity, complexity});
  return static_cast<int>(p.operations.size() - 1);
}

// Whether part i lies in a bore of part j about a coordinate axis, with no
// contact needed: a rod in a tube. It is long along the axis (3 times its
// width), inside j's bounding box, and j surrounds it closely with nothing
// between: rays across the axis from its middle, every 45 degrees, meet j
// first of all the parts, within 1.5 times i's width. The axis, or none.
std::optional<Eigen::Vector3d> boreAxis(const std::vector<TriangleMesh>& meshes, int i, int j, double tol) {
  const Eigen::AlignedBox3d a = meshes[static_cast<std::size_t>(i)].bounds(), b = meshes[static_cast<std::size_t>(j)].bounds();
  Eigen::AlignedBox3d around = b;
  around.min().array() -= tol;
  around.max().array() += tol;
  if (!around.contains(a)) return std::nullopt;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k), u = Eigen::Vector3d::Unit((k + 1) % 3),
                          w = Eigen::Vector3d::Unit((k + 2) % 3);
    const double width = std::max(a.sizes()[(k + 1) % 3], a.sizes()[(k + 2) % 3]);
    if (a.sizes()[k] < 3 * width) continue;
    bool surrounded = true;
    for (int r = 0; r < 8 && surrounded; ++r) {
      const double t = r * 3.14159265358979323846 / 4;
      const Eigen::Vector3d d = std::cos(t) * u + std::sin(t) * w;
      auto first = [&](int m) {
        const auto hits = rayHits(meshes[static_cast<std::size_t>(m)], a.center(), d);
        return hits.empty() ? 1e300 : *std::min_element(hits.begin(), hits.end());
      };
      const double reach = first(j);
      surrounded = reach <= 1.5 * width;
      for (int m = 0; m < static_cast<int>(meshes.size()) && surrounded; ++m)
        if (m != i && m != j && meshes[static_cast<std::size_t>(m)].bounds().intersects(b)) surrounded = first(m) > reach;
    }
    if (surrounded) return axis;
  }
  return std::nullopt;
}


// Gravity along the axis the parts are stacked along, in the sense under
// which most of them rest on each other: of the six axis senses under which
// the whole product stands, those of the axis with the most contact area
// facing along it (planar contacts' normals, cylindrical contacts' axes:
// what rests on what, what goes in from above), then the one under which
// most liaisons' two parts stand on their own (the smaller on the larger),
// then -z, -y, -x, +z, +y, +x (CAD's up is +z). The base is
// the largest part at the bottom (within 2% of the product's height of its
// lowest point), which a fixture holds.
// The CAD file's subassemblies that keep a plan: when the flat product comes
// apart (core/search/GreedyDisassembly), each is kept, in the tree's order, only if
// it still does with it and those kept before it whole; the others are left
// out with the reason. Products that do not come apart flat keep them all.
void keepPlannableSubassemblies(Product& p, ImportedProduct& out) {
  if (p.subassemblies.empty() || !out.analysis->blocking() ||
      greedyDisassembly(*out.analysis).outcome != GreedyDisassembly::Apart)
    return;
  std::vector<PartSet> kept;
  bool dropped = false;
  for (std::size_t k = 0; k < p.subassemblies.size();) {
    kept.push_back(p.subassemblies[k].parts);
    const GreedyDisassembly g = greedyDisassembly(*out.analysis, kept);
    if (g.outcome == GreedyDisassembly::Apart) {
      ++k;
      continue;
    }
    kept.pop_back();
    const PartSet& s = p.subassemblies[k].parts;
    out.leftOut.push_back("subassembly " + p.subassemblies[k].name + " of the CAD file: " +
                          (g.stuck.any() && g.stuck.subsetOf(s) ? "it cannot itself be taken apart"
                                                                 : "the product does not come apart with it kept whole") +
                          (g.stuck.any() ? " (" + p.partSetName(g.stuck) + " stays stuck: " + g.why + ")" : std::string()));
    p.subassemblies.erase(p.subassemblies.begin() + static_cast<std::ptrdiff_t>(k));
    out.subassemblyEvidence.erase(out.subassemblyEvidence.begin() + static_cast<std::ptrdiff_t>(k));
    dropped = true;
  }
  if (dropped) {
    const std::shared_ptr<const ProductAnalysis> before = out.analysis;
    out.analysis = std::make_shared<const ProductAnalysis>(p, *before);
  }
}

void proposeStability(Product& p, ImportedProduct& out, const ProductAnalysis& analysis) {
  p.hasGravity = true;
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  double stacked[3] = {0, 0, 0};
  for (const auto& c : out.contacts)
    if (c.kind == Contact::Planar || c.kind == Contact::Cylindrical || c.kind == Contact::Prismatic)
      for (int k = 0; k < 3; ++k)
        if (std::abs(c.axis.dot(axes[k])) > 0.95) stacked[k] += c.area;
  struct Choice {
    Eigen::Vector3d g;
    int axis = 0, base = -1, pairs = -1;
    std::string falls;
  };
  std::vector<Choice> choices;
  for (double sense : {-1.0, 1.0})
    for (int k = 0; k < 3; ++k) {
      Choice c;
      c.g = sense * axes[k], c.axis = k;
      p.gravity = c.g;
      double bottom = -1e300, top = 1e300;
      std::vector<double> low(p.parts.size());
      for (std::size_t i = 0; i < p.parts.size(); ++i) {
        low[i] = -1e300;
        for (const auto& v : p.parts[i].mesh->vertices) low[i] = std::max(low[i], v.dot(c.g));
        bottom = std::max(bottom, low[i]);
        for (const auto& v : p.parts[i].mesh->vertices) top = std::min(top, v.dot(c.g));
      }
      double most = -1;
      for (std::size_t i = 0; i < p.parts.size(); ++i) {
        if (low[i] < bottom - 0.02 * (bottom - top)) continue;
        const double v = meshShape(*p.parts[i].mesh).volume;
        if (v > most) most = v, c.base = static_cast<int>(i);
      }
      p.base = c.base;
      const Stability s(p, analysis.directions(), analysis.blocking());
      c.falls = s.explain(p, p.allParts());
      if (c.falls.empty()) {
        c.pairs = 0;
        for (const auto& l : p.liaisons) c.pairs += s.stable(PartSet::single(l.a) | PartSet::single(l.b)) ? 1 : 0;
      }
      choices.push_back(std::move(c));
    }
  std::vector<const Choice*> standing;
  for (const Choice& c : choices)
    if (c.pairs >= 0) standing.push_back(&c);
  std::stable_sort(standing.begin(), standing.end(), [&](const Choice* x, const Choice* y) {
    return stacked[x->axis] != stacked[y->axis] ? stacked[x->axis] > stacked[y->axis] : x->pairs > y->pairs;
  });
  // A product small enough to plan in moments is planned under each, in
  // that order: the first under which it has a plan wins.
  const Choice* best = standing.empty() ? nullptr : standing.front();
  bool planned = false;
  if (standing.size() > 1 && estimateCandidateSplits(p).splits <= 1e5)
    for (const Choice* c : standing) {
      p.gravity = c->g, p.base = c->base;
      const ProductAnalysis trial(p, analysis);
      BuildOptions o;
      o.maxRootSplits = 1e5;
      o.deadline = Deadline::in(5);
      const BuildResult built = trial.buildGraph(o);
      if (built.status == BuildStatus::Complete && bestAssemblyPlans(built.graph, p, PlanOptions{}).status == PlanStatus::Solved) {
        best = c, planned = true;
        break;
      }
    }
  if (!best) {
    p.hasGravity = false;
    p.base = -1;
    out.stabilityEvidence = "none proposed: the whole product stands along no axis from its bottom (along -z " + choices[0].falls + ")";
    return;
  }
  p.gravity = best->g, p.base = best->base;
  const std::string name = analysis.directions().names[static_cast<std::size_t>(analysis.directions().find(best->g))];
  out.stabilityEvidence = "gravity along " + name + ": the whole product stands, and " + std::to_string(best->pairs) + " of its " +
                          std::to_string(p.liaisons.size()) + " liaisons' pairs stand on their own" +
                          (best == &choices[0] ? " (the file's z points up)" : "") +
                          (planned && best != standing.front() ? "; it plans so, not along the axis most contacts face" : "") +
                          "; the base, held by a fixture: " +
                          p.parts[static_cast<std::size_t>(best->base)].name + ", the largest part at the bottom";
}

}  // namespace

ImportedProduct importProduct(const std::string& sourcePath, const ImportOptions& o) {
  const Source src = readSource(sourcePath, o);
  ImportedProduct out;
  Product& p = out.product;
  p.name = o.name.empty() ? src.name : o.name;
  p.units = src.units;
  if (!o.units.empty()) {
    if (o.units != "mm" && o.units != "cm" && o.units != "m" && o.units != "in")
      throw InputError(src.file, o.unitsName, "the units are \"mm\", \"cm\", \"m\" or \"in\"");
    if (src.unitGiven)
      throw InputError(src.file, o.unitsName,
                       "a STEP or IGES file names its unit (read in mm): " + o.unitsName + " is for meshes");
    p.units = o.units;
  }
  p.sourceFile = src.file;
  p.operations = {{"screw", 4, 4}, {"insert", 2, 2}, {"place", 1, 1}};
  std::vector<TriangleMesh> meshes;
  Eigen::AlignedBox3d all;
  for (std::size_t k = 0; k < src.parts.size(); ++k) {
    const auto& [name, mesh] = src.parts[k];
    Part part;
    part.name = name;
    part.meshPath = mesh;
    TriangleMesh loaded;
    try {
      loaded = mesh.empty() ? src.inlineMeshes[k] : loadMesh(mesh);
    } catch (const InputError& e) {  // a manifest's entry names its mesh
      if (src.places[k].empty()) throw;
      throw InputError(src.file, src.places[k] + ".mesh", "mesh \"" + mesh + "\": " + e.reason());
    }
    if (const std::string note = orientAndCheck(loaded); !note.empty())
      p.warnings.push_back((mesh.empty() ? src.file + ": part \"" + name + "\"" : mesh) + ": " + note);
    // A manifest's pose places the mesh; the part is written in its
    // assembled pose (its own STL file).
    const bool posed = k < src.poses.size() && !src.poses[k].isApprox(Eigen::Isometry3d::Identity());
    if (posed) loaded = loaded.transformed(src.poses[k]);
    if (k < src.colours.size() && src.colours[k]) part.colour = *src.colours[k];
    out.coloured.push_back(k < src.colours.size() && src.colours[k] ? 1 : 0);
    part.mesh = std::make_shared<const TriangleMesh>(std::move(loaded));
    all.extend(part.mesh->bounds());
    meshes.push_back(*part.mesh);
    p.parts.push_back(std::move(part));
    out.meshFiles.push_back(posed ? "" : mesh);
  }
  // 0.1 mm: CAD meshes lie up to 0.05 mm inside their surfaces; but no
  // more than a thousandth of the product's size (a product normalised to
  // 10 units is not 10 mm across) and no less than a ten-thousandth.
  const double mm = p.units == "cm" ? 0.1 : p.units == "m" ? 0.001 : p.units == "in" ? 1 / 25.4 : 1.0;
  const double size = all.diagonal().norm();
  p.contactTolerance = o.tolerance > 0 ? o.tolerance : std::max(std::min(0.1 * mm, 1e-3 * size), 1e-4 * size);
  if (const double inMm = size / mm; o.units.empty() && !src.unitGiven && (inMm < 20 || inMm > 50000)) {
    std::ostringstream w;
    w << src.file << ": the product is " << std::setprecision(3) << size << " " << p.units << " across, "
      << (inMm < 20 ? "small" : "large") << " for an assembly: if its unit is not " << p.units
      << ", give " << o.unitsName << " (mm, cm, m or in)";
    p.warnings.push_back(w.str());
  }
  std::vector<Contact> contacts = detectContacts(meshes, p.contactTolerance);
  // Fitted axes and normals carry the meshing's noise: within a degree of a
  // coordinate axis, or of an axis found before, they are taken to be it
  // (each distinct one is a candidate direction the planner sweeps).
  std::vector<Eigen::Vector3d> known{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  const double oneDegree = std::cos(3.14159265358979323846 / 180);
  auto snapped = [&](const Eigen::Vector3d& axis) -> Eigen::Vector3d {
    auto same = std::find_if(known.begin(), known.end(), [&](const Eigen::Vector3d& k) { return std::abs(k.dot(axis)) > oneDegree; });
    if (same == known.end()) {
      known.push_back(axis);
      return axis;
    }
    return same->dot(axis) > 0 ? *same : -*same;
  };
  auto interference = [&](int i, int j) {
    const TriangleMesh a = erode(meshes[static_cast<std::size_t>(i)], p.contactTolerance / 2);
    const TriangleMesh b = erode(meshes[static_cast<std::size_t>(j)], p.contactTolerance / 2);
    return analyseInterference(a, b, 4 * p.contactTolerance);
  };
  const std::vector<std::pair<int, int>> deep = DirectionalBlocking::findOverlaps(p).deep;
  // A shallow overlap (the blocking test takes it for a fit with no
  // clearance) whose crossing faces turn about one axis is a cylindrical
  // contact: a shank drawn a little larger than its hole.
  for (auto& c : contacts) {
    if (c.kind != Contact::Overlap || std::count(deep.begin(), deep.end(), std::pair{c.a, c.b})) continue;
    const Interference f = interference(c.a, c.b);
    if (f.shape != Interference::Fit) continue;
    c.kind = Contact::Cylindrical;
    c.axis = f.axis, c.point = f.point, c.radius = f.radius;
    c.evidence = "the meshes interpenetrate a little about one axis (radius " + fixedText(f.radius) +
                 "): drawn with no clearance, the surfaces turn about it";
  }
  for (auto& c : contacts)
    if (c.kind != Contact::Overlap && c.kind != Contact::Other) c.axis = snapped(c.axis);  // (a cylinder keeps its fitted point)

  // Deep interpenetrations: threads and press fits are fits (rigid,
  // screwed or pressed, free along their axis); any other shape is a defect
  // to report, with the line of product.json that accepts it.
  struct FoundFit {
    int a, b;
    Interference f;
  };
  std::vector<FoundFit> fits;
  for (auto [i, j] : deep) {
    fits.push_back({std::min(i, j), std::max(i, j), interference(i, j)});
    if (i > j) fits.back().f.inner = 1 - fits.back().f.inner;
    if (fits.back().f.shape != Interference::Fit) {
      out.overlaps.push_back(overlapAdvice(p.parts[static_cast<std::size_t>(i)].name, p.parts[static_cast<std::size_t>(j)].name,
                                           fits.back().f));
      fits.pop_back();
    } else {
      fits.back().f.axis = snapped(fits.back().f.axis);
    }
  }

  // Fasteners, from the contacts and the fits (a thread holds as a shank does).
  std::vector<Contact> holding = contacts;
  const std::size_t firstFit = holding.size();  // (contacts grows below: parts in bores)
  for (const FoundFit& f : fits) {
    Contact c;
    c.a = f.a, c.b = f.b;
    c.kind = Contact::Cylindrical;
    c.axis = f.f.axis, c.point = f.f.point, c.radius = f.f.radius;
    holding.push_back(c);
  }
  const Fasteners fasteners = findFasteners(meshes, holding, p.contactTolerance);
  out.fasteners = fasteners.parts();
  std::vector<std::string> names;
  for (const auto& part : p.parts) names.push_back(part.name);

  // Parts in a bore of another without touching it: a cylindrical liaison.
  std::set<std::pair<int, int>> touching;
  for (const auto& c : contacts) touching.insert({c.a, c.b});
  for (int i = 0; i < p.partCount(); ++i)
    for (int j = 0; j < p.partCount(); ++j) {
      if (i == j || touching.count({std::min(i, j), std::max(i, j)})) continue;
      const auto axis = boreAxis(meshes, i, j, p.contactTolerance);
      if (!axis) continue;
      Contact c;
      c.a = std::min(i, j), c.b = std::max(i, j);
      c.kind = Contact::Cylindrical;
      c.axis = snapped(*axis);
      c.point = meshes[static_cast<std::size_t>(i)].bounds().center();
      c.evidence = "no contact, but " + p.parts[static_cast<std::size_t>(i)].name + " lies in a bore of " +
                   p.parts[static_cast<std::size_t>(j)].name + " (it surrounds it closely over its whole length)";
      contacts.push_back(c);
      touching.insert({c.a, c.b});
    }

  for (const auto& c : contacts) {
    Liaison l;
    l.a = c.a, l.b = c.b;
    std::string why = std::string(contactKindName(c.kind)) + " contact: " + c.evidence;
    if (const int f = fasteners.holding(c); f >= 0) {
      l.joint.type = JointType::Rigid;
      l.operation = operationIndex(p, "screw", 4);
      const int seated = fasteners.seated(c);  // a bolt's head or a nut's seat
      l.seat = seated >= 0 && fasteners.role[static_cast<std::size_t>(seated)] == Fasteners::Nut;
      why += "; " + (seated >= 0 ? fasteners.seatNote(seated, names) : fasteners.why(f, names));
    } else if (c.kind == Contact::Cylindrical) {
      l.joint.type = JointType::Cylindrical;
      l.joint.axis = c.axis;
      l.joint.point = c.point;
      l.operation = operationIndex(p, "insert", 2);
    } else if (c.kind == Contact::Prismatic) {
      l.joint.type = JointType::Prismatic;
      l.joint.axis = c.axis;
      l.operation = operationIndex(p, "insert", 2);
    } else if (c.kind == Contact::Planar) {
      l.joint.type = JointType::Planar;
      l.joint.axis = c.axis;
      l.operation = operationIndex(p, "place", 1);
    } else if (c.kind == Contact::Overlap) {
      l.joint.type = JointType::Rigid;
      l.operation = operationIndex(p, "press", 3);
    } else {
      l.joint.type = JointType::Rigid;
      l.operation = operationIndex(p, "place", 1);
    }
    p.liaisons.push_back(l);
    out.contacts.push_back(c);
    out.evidence.push_back(why);
  }

  for (std::size_t n = 0; n < fits.size(); ++n) {
    const FoundFit& found = fits[n];
    const Interference& f = found.f;
    std::size_t k = 0;
    while (k < p.liaisons.size() && !(p.liaisons[k].a == found.a && p.liaisons[k].b == found.b)) ++k;
    if (k == p.liaisons.size()) continue;  // (every interpenetrating pair is in contact)
    Liaison& l = p.liaisons[k];
    l.joint = Joint{};  // rigid
    l.operation = f.threaded ? operationIndex(p, "screw", 4) : operationIndex(p, "press", 3);
    l.hasFit = true;
    l.fit.axis = f.axis;
    l.fit.point = f.point;
    l.fit.inside = f.inner == 0 ? found.a : found.b;
    out.evidence[k] = std::string("interpenetrating: ") + f.evidence + "; " +
                      p.parts[static_cast<std::size_t>(l.fit.inside)].name + " is inside: " +
                      (f.threaded ? "screwed" : "pressed") + ", rigid, free along the axis while it goes in";
    if (const int fastener = fasteners.holding(holding[firstFit + n]); fastener >= 0)
      out.evidence[k] += "; " + fasteners.why(fastener, names);
  }

  // A CAD file's assembly tree: each inner node a declared subassembly
  // where it is valid as one (connected, nested or disjoint), each shape
  // used more than once a group of interchangeable parts where they share
  // a role.
  for (const auto& w : src.warnings) p.warnings.push_back(w);
  if (!o.flatten)
    for (const auto& node : src.tree) {
      NamedPartSet s{partName(node.name), {}};
      for (int i : node.parts) s.parts.set(i);
      if (s.parts.count() < 2 || s.parts == p.allParts()) continue;
      p.subassemblies.push_back(s);
      if (const std::string why = subassemblyProblem(p, p.subassemblies.size() - 1); !why.empty()) {
        out.leftOut.push_back("subassembly " + s.name + " of the CAD file: " + why);
        p.subassemblies.pop_back();
        continue;
      }
      out.subassemblyEvidence.push_back("the CAD file's assembly tree holds \"" + node.name + "\"");
    }
  std::map<int, std::vector<int>> byShape;
  for (std::size_t k = 0; k < src.shapes.size(); ++k) byShape[src.shapes[k]].push_back(static_cast<int>(k));
  for (const auto& [shape, members] : byShape) {
    if (members.size() < 2) continue;
    NamedPartSet g{p.parts[static_cast<std::size_t>(members[0])].name + "_group", {}};
    for (int i : members) g.parts.set(i);
    p.interchangeable.push_back(g);
    if (const std::string why = interchangeableProblem(p, p.interchangeable.size() - 1); !why.empty()) {
      out.leftOut.push_back("the " + std::to_string(members.size()) + " instances of one shape (" + g.name + "): " + why);
      p.interchangeable.pop_back();
      continue;
    }
    out.groupEvidence.push_back(std::to_string(members.size()) + " instances of one shape in the CAD file");
  }

  // The blocking relation, swept once: for the stability proposal and for
  // planning what is written (ImportedProduct::analysis).
  if (o.stability || o.analyse) {
    const ProductAnalysis geometry(p, o.threads);
    if (o.stability) proposeStability(p, out, geometry);
    out.analysis = std::make_shared<const ProductAnalysis>(p, geometry);
    keepPlannableSubassemblies(p, out);
  }

  // The contact graph's components.
  std::vector<int> root(p.parts.size());
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[static_cast<std::size_t>(x)] != x) x = root[static_cast<std::size_t>(x)] = root[static_cast<std::size_t>(root[static_cast<std::size_t>(x)])];
    return x;
  };
  for (const auto& l : p.liaisons) root[static_cast<std::size_t>(find(l.a))] = find(l.b);
  std::map<int, std::vector<int>> groups;
  for (int i = 0; i < p.partCount(); ++i) groups[find(i)].push_back(i);
  for (auto& [r, members] : groups) out.components.push_back(members);
  std::sort(out.components.begin(), out.components.end(),
            [](const auto& a, const auto& b) { return a.size() != b.size() ? a.size() > b.size() : a < b; });
  if (out.components.size() > 1) out.gaps = componentGaps(meshes, out.components);
  return out;
}

std::string importedProductJson(const ImportedProduct& imported, const std::vector<std::string>& meshPaths) {
  const Product& p = imported.product;
  using J = nlohmann::ordered_json;
  auto vec = [](const Eigen::Vector3d& v) {
    auto r = [](double x) { return std::abs(x) < 1e-9 ? 0.0 : std::round(x * 1e6) / 1e6 + 0.0; };  // (+ 0.0: no -0)
    return J::array({r(v.x()), r(v.y()), r(v.z())});
  };
  J j;
  j["format"] = "asmplan-product/1";
  j["name"] = p.name;
  j["units"] = p.units;
  j["contact_tolerance"] = std::round(p.contactTolerance * 1e6) / 1e6;
  if (p.hasGravity) {
    J st = {{"gravity", vec(p.gravity)}};
    if (p.base >= 0) st["base"] = p.parts[static_cast<std::size_t>(p.base)].name;
    st["detected"] = {{"guess", imported.stabilityEvidence}, {"review", true}};
    j["stability"] = st;
  }
  J parts = J::array();
  // A colour each, from a palette of muted, distinct hues, so that the parts
  // tell apart in the pictures (the meshes carry none).
  static const char* palette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#b07aa1",
                                  "#76b7b2", "#edc948", "#9c755f", "#bab0ac", "#ff9da7"};
  for (std::size_t i = 0; i < p.parts.size(); ++i) {
    J colour = palette[i % 10];
    if (i < imported.coloured.size() && imported.coloured[i]) {
      char hex[8];
      auto byte = [](float x) { return static_cast<int>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255)); };
      std::snprintf(hex, sizeof hex, "#%02x%02x%02x", byte(p.parts[i].colour[0]), byte(p.parts[i].colour[1]),
                    byte(p.parts[i].colour[2]));
      colour = hex;
    }
    parts.push_back({{"name", p.parts[i].name}, {"mesh", meshPaths[i]}, {"colour", colour}});
  }
  j["parts"] = parts;
  J liaisons = J::array();
  for (std::size_t k = 0; k < p.liaisons.size(); ++k) {
    const Liaison& l = p.liaisons[k];
    J joint;
    joint["type"] = std::string(jointTypeName(l.joint.type));
    switch (l.joint.type) {  // the fields ProductLoader reads for each type
      case JointType::Rigid: break;
      case JointType::Cylindrical:
      case JointType::Revolute:
        joint["axis"] = vec(l.joint.axis);
        joint["point"] = vec(l.joint.point);
        break;
      case JointType::Prismatic: joint["axis"] = vec(l.joint.axis); break;
      case JointType::Spherical: joint["centre"] = vec(l.joint.point); break;
      case JointType::Planar: joint["normal"] = vec(l.joint.axis); break;
    }
    J liaison = {{"parts", {p.parts[static_cast<std::size_t>(l.a)].name, p.parts[static_cast<std::size_t>(l.b)].name}},
                 {"joint", joint},
                 {"operation", p.operations[static_cast<std::size_t>(l.operation)].name}};
    if (l.seat) liaison["seat"] = true;
    if (l.hasFit)
      liaison["fit"] = {{"axis", vec(l.fit.axis)},
                        {"point", vec(l.fit.point)},
                        {"inside", p.parts[static_cast<std::size_t>(l.fit.inside)].name}};
    liaison["detected"] = {{"guess", imported.evidence[k]}, {"review", true}};
    liaisons.push_back(liaison);
  }
  j["liaisons"] = liaisons;
  auto sets = [&](const std::vector<NamedPartSet>& list, const std::vector<std::string>& evidence) {
    J a = J::array();
    for (std::size_t k = 0; k < list.size(); ++k) {
      J names = J::array();
      list[k].parts.forEach([&](int i) { names.push_back(p.parts[static_cast<std::size_t>(i)].name); });
      a.push_back({{"name", list[k].name}, {"parts", names}, {"detected", {{"guess", evidence[k]}, {"review", true}}}});
    }
    return a;
  };
  if (!p.interchangeable.empty()) j["interchangeable"] = sets(p.interchangeable, imported.groupEvidence);
  if (!p.subassemblies.empty()) j["subassemblies"] = sets(p.subassemblies, imported.subassemblyEvidence);
  J ops = J::object();
  for (const auto& op : p.operations) ops[op.name] = op.complexity;
  j["operations"] = ops;
  return j.dump(1) + "\n";
}

}  // namespace asmplan
