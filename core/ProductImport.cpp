#include "core/ProductImport.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/InputError.hpp"
#include "core/JsonReader.hpp"
#include "core/MeshLoader.hpp"
#include "core/MeshQuality.hpp"

namespace asmplan {

namespace fs = std::filesystem;

namespace {

const std::set<std::string> kMeshExtensions{".stl", ".obj", ".ply", ".gltf", ".glb", ".off", ".3mf", ".dae", ".fbx"};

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
  std::vector<std::pair<std::string, std::string>> parts;  // name, mesh path ("" for the parts of one file)
  std::vector<TriangleMesh> inlineMeshes;                  // the parts of a multi-mesh file
  std::vector<std::string> places;                         // per part, in a manifest: "parts[k]"
};

Source readSource(const std::string& source) {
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
    }
  } else if (fs::is_directory(path)) {
    s.file = path.string();
    s.name = fs::absolute(path).lexically_normal().filename().string();
    if (s.name.empty()) s.name = fs::absolute(path).parent_path().filename().string();
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(path))
      if (e.is_regular_file() && kMeshExtensions.count(lower(e.path().extension().string()))) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) s.parts.emplace_back(f.stem().string(), f.string());
  } else if (kMeshExtensions.count(lower(path.extension().string()))) {
    // One file holding every part (glTF nodes, OBJ groups, ...).
    s.file = path.string();
    s.name = path.stem().string();
    for (auto& [name, mesh] : loadMeshParts(s.file)) {
      s.parts.emplace_back(name, "");
      s.inlineMeshes.push_back(std::move(mesh));
    }
  } else {
    throw InputError(source, "", "give a folder of meshes (one part per file), a manifest.json or one multi-mesh file");
  }
  if (s.parts.empty()) throw InputError(s.file, "", "no meshes found (" + std::to_string(kMeshExtensions.size()) + " formats: .stl, .obj, .ply, .gltf, ...)");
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

// Extent of a mesh along a unit axis.
// Whether the contact's axis, at the contact, runs through m's solid (a pin
// or a bolt in a hole) rather than through a bore of it (a sleeve on a
// shaft): the parity of a ray across the axis through m's triangles.
bool axisInsideSolid(const TriangleMesh& m, const Contact& c) {
  const Eigen::Vector3d o = c.point, d = c.axis.unitOrthogonal();
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d &a = m.vertices[t[0]], e1 = m.vertices[t[1]] - a, e2 = m.vertices[t[2]] - a;
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-12) continue;
    const Eigen::Vector3d q = o - a;
    const double u = q.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d r = q.cross(e1);
    const double v = d.dot(r) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(r) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

double extent(const TriangleMesh& m, const Eigen::Vector3d& axis) {
  double lo = 1e300, hi = -1e300;
  for (const auto& v : m.vertices) lo = std::min(lo, v.dot(axis)), hi = std::max(hi, v.dot(axis));
  return hi - lo;
}

}  // namespace

ImportedProduct importProduct(const std::string& sourcePath, const ImportOptions& o) {
  const Source src = readSource(sourcePath);
  ImportedProduct out;
  Product& p = out.product;
  p.name = o.name.empty() ? src.name : o.name;
  p.units = src.units;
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
    part.mesh = std::make_shared<const TriangleMesh>(std::move(loaded));
    all.extend(part.mesh->bounds());
    meshes.push_back(*part.mesh);
    p.parts.push_back(std::move(part));
    out.meshFiles.push_back(mesh);
  }
  // 0.1 mm: CAD meshes lie up to 0.05 mm inside their surfaces.
  const double mm = p.units == "cm" ? 0.1 : p.units == "m" ? 0.001 : p.units == "in" ? 1 / 25.4 : 1.0;
  p.contactTolerance = o.tolerance > 0 ? o.tolerance : std::max(0.1 * mm, 1e-4 * all.diagonal().norm());
  std::vector<Contact> contacts = detectContacts(meshes, p.contactTolerance);
  // Fitted axes and normals carry the meshing's noise: within a degree of a
  // coordinate axis, or of an axis found before, they are taken to be it
  // (each distinct one is a candidate direction the planner sweeps).
  std::vector<Eigen::Vector3d> known{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  const double oneDegree = std::cos(3.14159265358979323846 / 180);
  for (auto& c : contacts) {
    if (c.kind != Contact::Planar && c.kind != Contact::Cylindrical) continue;
    auto same = std::find_if(known.begin(), known.end(), [&](const Eigen::Vector3d& k) { return std::abs(k.dot(c.axis)) > oneDegree; });
    if (same == known.end()) {
      known.push_back(c.axis);
      continue;
    }
    c.axis = same->dot(c.axis) > 0 ? *same : -*same;  // (a cylinder keeps its fitted point)
  }

  // Fasteners: long along an axis that their cylindrical contacts with two
  // or more parts share.
  std::vector<char> fastener(p.parts.size(), 0);
  std::vector<Eigen::Vector3d> fastenerAxis(p.parts.size(), Eigen::Vector3d::UnitZ());
  for (int i = 0; i < p.partCount(); ++i) {
    std::vector<const Contact*> cyl, heads;
    for (const auto& c : contacts)
      if ((c.a == i || c.b == i) && c.kind == Contact::Cylindrical) cyl.push_back(&c);
    if (cyl.empty()) continue;
    const Eigen::Vector3d axis = cyl[0]->axis;
    bool coaxial = true;
    for (const Contact* c : cyl) {
      const Eigen::Vector3d off = c->point - cyl[0]->point;
      const double across = (off - off.dot(axis) * axis).norm();
      coaxial = coaxial && std::abs(c->axis.dot(axis)) > 0.99 && across < std::max(0.5 * cyl[0]->radius, 10 * p.contactTolerance);
    }
    // A head seated on a face across the axis counts as holding a part too.
    for (const auto& c : contacts)
      if ((c.a == i || c.b == i) && c.kind == Contact::Planar && std::abs(c.axis.dot(axis)) > 0.99) heads.push_back(&c);
    if (cyl.size() + heads.size() < 2) continue;
    const TriangleMesh& m = meshes[static_cast<std::size_t>(i)];
    const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
    const double along = extent(m, axis), width = std::max(extent(m, u), extent(m, w));
    // Small beside what it joins, and sitting in their holes (the contacts
    // are on its own outer radius, not inside it).
    bool small = true, inHoles = false;
    for (const auto* list : {&cyl, &heads})
      for (const Contact* c : *list) {
        const int other = c->a == i ? c->b : c->a;
        small = small && m.bounds().diagonal().norm() < 0.5 * meshes[static_cast<std::size_t>(other)].bounds().diagonal().norm();
      }
    // The contact is on its own outer surface: its axis runs through it (a
    // bolt whose head is far wider than its shank counts too).
    for (const Contact* c : cyl) inHoles = inHoles || c->radius > 0.3 * width || axisInsideSolid(m, *c);
    if (coaxial && small && inHoles && along >= 1.5 * width) {
      fastener[static_cast<std::size_t>(i)] = 1;
      fastenerAxis[static_cast<std::size_t>(i)] = axis;
      out.fasteners.push_back(i);
    }
  }

  for (const auto& c : contacts) {
    Liaison l;
    l.a = c.a, l.b = c.b;
    std::string why = std::string(contactKindName(c.kind)) + " contact: " + c.evidence;
    const int f = fastener[static_cast<std::size_t>(c.a)] ? c.a : fastener[static_cast<std::size_t>(c.b)] ? c.b : -1;
    const bool held = f >= 0 && (c.kind == Contact::Cylindrical ||
                                 (c.kind == Contact::Planar && std::abs(c.axis.dot(fastenerAxis[static_cast<std::size_t>(f)])) > 0.99));
    if (held) {
      l.joint.type = JointType::Rigid;
      l.operation = operationIndex(p, "screw", 4);
      why += "; " + p.parts[static_cast<std::size_t>(f)].name +
             " looks like a fastener (long along its axis, small, in the holes of the parts it holds): screwed, rigid";
    } else if (c.kind == Contact::Cylindrical) {
      l.joint.type = JointType::Cylindrical;
      l.joint.axis = c.axis;
      l.joint.point = c.point;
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
  return out;
}

std::string importedProductJson(const ImportedProduct& imported, const std::vector<std::string>& meshPaths) {
  const Product& p = imported.product;
  using J = nlohmann::ordered_json;
  auto vec = [](const Eigen::Vector3d& v) {
    auto r = [](double x) { return std::abs(x) < 1e-9 ? 0.0 : std::round(x * 1e6) / 1e6; };
    return J::array({r(v.x()), r(v.y()), r(v.z())});
  };
  J j;
  j["format"] = "asmplan-product/1";
  j["name"] = p.name;
  j["units"] = p.units;
  j["contact_tolerance"] = std::round(p.contactTolerance * 1e6) / 1e6;
  J parts = J::array();
  // A colour each, from a palette of muted, distinct hues, so that the parts
  // tell apart in the pictures (the meshes carry none).
  static const char* palette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#b07aa1",
                                  "#76b7b2", "#edc948", "#9c755f", "#bab0ac", "#ff9da7"};
  for (std::size_t i = 0; i < p.parts.size(); ++i)
    parts.push_back({{"name", p.parts[i].name}, {"mesh", meshPaths[i]}, {"colour", palette[i % 10]}});
  j["parts"] = parts;
  J liaisons = J::array();
  for (std::size_t k = 0; k < p.liaisons.size(); ++k) {
    const Liaison& l = p.liaisons[k];
    J joint;
    joint["type"] = std::string(jointTypeName(l.joint.type));
    if (l.joint.type == JointType::Cylindrical) {
      joint["axis"] = vec(l.joint.axis);
      joint["point"] = vec(l.joint.point);
    } else if (l.joint.type == JointType::Planar) {
      joint["normal"] = vec(l.joint.axis);
    }
    liaisons.push_back({{"parts", {p.parts[static_cast<std::size_t>(l.a)].name, p.parts[static_cast<std::size_t>(l.b)].name}},
                        {"joint", joint},
                        {"operation", p.operations[static_cast<std::size_t>(l.operation)].name},
                        {"detected", {{"guess", imported.evidence[k]}, {"review", true}}}});
  }
  j["liaisons"] = liaisons;
  J ops = J::object();
  for (const auto& op : p.operations) ops[op.name] = op.complexity;
  j["operations"] = ops;
  return j.dump(1) + "\n";
}

}  // namespace asmplan
