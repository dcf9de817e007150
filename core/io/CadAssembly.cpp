#include "core/io/CadAssembly.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <unordered_map>

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Poly_Triangulation.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <StepData_StepModel.hxx>
#include <StepRepr_NextAssemblyUsageOccurrence.hxx>
#include <ShapeFix_Solid.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDF_Tool.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Shell.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Trsf.hxx>

#include "core/support/ByteSize.hpp"
#include "core/support/FileKinds.hpp"
#include "core/support/InputError.hpp"

namespace asmplan {

namespace {

enum class CadFormat { None, Step, Iges };

CadFormat formatOf(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".step" || ext == ".stp") return CadFormat::Step;
  if (ext == ".iges" || ext == ".igs") return CadFormat::Iges;
  return CadFormat::None;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// Open CASCADE reports progress and its translators' statistics on standard
// output, where asmplan writes its results (JSON included): it must stay quiet.
void silenceOpenCascade() {
  static std::once_flag once;
  std::call_once(once, [] { Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream)); });
}

// Before anything is parsed: the file exists, is a STEP or IGES file by its
// name, opens, and is not larger than the limit.
void checkFile(const std::string& path, const MeshLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "the CAD file does not exist");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a folder, not a STEP or IGES file");
  if (formatOf(path) == CadFormat::None)
    throw InputError(path, "", "not a STEP or IGES file: the name must end in .step, .stp, .iges or .igs");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError(path, "", "cannot open the CAD file for reading");
  }
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes == 0) throw InputError(path, "", "the CAD file is empty");
  if (!ec && bytes > limits.maxFileBytes)
    throw InputError(path, "", "the CAD file has " + byteSizeText(static_cast<double>(bytes)) + ", more than the limit of " +
                                   byteSizeText(static_cast<double>(limits.maxFileBytes)) +
                                   ": export the assembly's subassemblies as separate files");
}

[[noreturn]] void noShapes(const std::string& path) {
  throw InputError(path, "", "the file holds no shapes (no solids, surfaces or assemblies)");
}

[[noreturn]] void readerFailed(const std::string& path, CadFormat format, const std::string& why) {
  throw InputError(path, "", std::string(format == CadFormat::Step ? "the STEP" : "the IGES") + " reader failed: " + why);
}

std::string whyNotRead(IFSelect_ReturnStatus status, CadFormat format) {
  if (status == IFSelect_RetVoid) return "the file holds no data";
  return format == CadFormat::Step ? "the file is not STEP (ISO 10303-21) or is damaged"
                                   : "the file is not IGES or is damaged";
}

// Short names of the units the translators report ("MILLIMETRE", "INCH"...).
std::string unitName(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  static const std::map<std::string, std::string> known{
      {"MILLIMETRE", "mm"}, {"MILLIMETER", "mm"}, {"MM", "mm"},    {"CENTIMETRE", "cm"}, {"CENTIMETER", "cm"},
      {"CM", "cm"},         {"METRE", "m"},       {"METER", "m"},  {"M", "m"},           {"INCH", "inch"},
      {"IN", "inch"},       {"FOOT", "foot"},     {"FT", "foot"},  {"MICROMETRE", "µm"}, {"MICRON", "µm"},
      {"UM", "µm"},         {"KILOMETRE", "km"},  {"KM", "km"},    {"MIL", "mil"},       {"MILE", "mile"}};
  const auto k = known.find(s);
  if (k != known.end()) return k->second;
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The file's declared length units, distinct, in the order found.
std::string stepUnits(STEPControl_Reader& reader) {
  TColStd_SequenceOfAsciiString lengths, angles, solidAngles;
  reader.FileUnits(lengths, angles, solidAngles);
  std::vector<std::string> names;
  for (int i = 1; i <= lengths.Length(); ++i) {
    const std::string n = unitName(lengths.Value(i).ToCString());
    if (!n.empty() && std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string igesUnit(const IGESCAFControl_Reader& reader) {
  const Handle(IGESData_IGESModel) model = reader.IGESModel();
  if (model.IsNull()) return "";
  const IGESData_GlobalSection& g = model->GlobalSection();
  // The unit flag is authoritative; the name is only read with flag 3.
  static const std::map<int, std::string> flags{{1, "inch"}, {2, "mm"},  {4, "foot"}, {5, "mile"}, {6, "m"},
                                                {7, "km"},   {8, "mil"}, {9, "µm"},   {10, "cm"},  {11, "microinch"}};
  const auto f = flags.find(g.UnitFlag());
  if (f != flags.end()) return f->second;
  return g.UnitName().IsNull() ? "" : unitName(g.UnitName()->ToCString());
}

// An XCAF document, closed at the end of the scope (the application keeps
// every open document).
class Document {
 public:
  Document() { XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc_); }
  ~Document() {
    try {
      XCAFApp_Application::GetApplication()->Close(doc_);
    } catch (const Standard_Failure&) {
    }
  }
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;
  Handle(TDocStd_Document)& get() { return doc_; }

 private:
  Handle(TDocStd_Document) doc_;
};

// The STEP reader names an instance (a NEXT_ASSEMBLY_USAGE_OCCURRENCE)
// without a name after its id, often a bare counter ('7', 'NAUO7'): those ids
// are no names, and the instance is named after its shape instead.
std::set<std::string> unnamedInstanceIds(STEPControl_Reader& reader) {
  std::set<std::string> ids;
  const Handle(StepData_StepModel) model = reader.StepModel();
  if (model.IsNull()) return ids;
  for (int i = 1; i <= model->NbEntities(); ++i) {
    const auto nauo = Handle(StepRepr_NextAssemblyUsageOccurrence)::DownCast(model->Value(i));
    if (nauo.IsNull() || nauo->Id().IsNull()) continue;
    const bool named = !nauo->Name().IsNull() && nauo->Name()->UsefullLength() > 0;
    const bool described = nauo->HasDescription() && !nauo->Description().IsNull() && nauo->Description()->UsefullLength() > 0;
    if (!named && !described) ids.insert(nauo->Id()->ToCString());
  }
  return ids;
}

struct FileFacts {
  std::string unit;                      // as the file declares it
  std::set<std::string> unnamedIds;      // STEP: ids that stand in for missing instance names
};

// Fills `doc` with the file's shapes, names and colours, its lengths in
// millimetres (the document's unit is set before the transfer, so the
// translators scale to it whatever the file's unit and xstep.cascade.unit).
FileFacts readDocument(const std::string& path, CadFormat format, Handle(TDocStd_Document)& doc) {
  FileFacts facts;
  XCAFDoc_DocumentTool::SetLengthUnit(doc, 1.0, UnitsMethods_LengthUnit_Millimeter);
  try {
    if (format == CadFormat::Step) {
      STEPCAFControl_Reader reader;
      reader.SetNameMode(true);
      reader.SetColorMode(true);
      reader.SetLayerMode(true);
      const IFSelect_ReturnStatus status = reader.ReadFile(path.c_str());
      if (status != IFSelect_RetDone) readerFailed(path, format, whyNotRead(status, format));
      facts.unit = stepUnits(reader.ChangeReader());
      facts.unnamedIds = unnamedInstanceIds(reader.ChangeReader());
      if (reader.NbRootsForTransfer() == 0) noShapes(path);
      if (!reader.Transfer(doc)) readerFailed(path, format, "no shape of the file could be translated");
    } else {
      IGESCAFControl_Reader reader;
      reader.SetNameMode(true);
      reader.SetColorMode(true);
      reader.SetLayerMode(true);
      const IFSelect_ReturnStatus status = reader.ReadFile(path.c_str());
      if (status != IFSelect_RetDone) readerFailed(path, format, whyNotRead(status, format));
      // The IGES reader accepts any text, reading nothing from what is not IGES.
      if (reader.IGESModel().IsNull() || reader.IGESModel()->NbEntities() == 0)
        readerFailed(path, format, whyNotRead(IFSelect_RetError, format));
      facts.unit = igesUnit(reader);
      if (reader.NbRootsForTransfer() == 0) noShapes(path);
      if (!reader.Transfer(doc)) readerFailed(path, format, "no shape of the file could be translated");
    }
  } catch (const Standard_Failure& e) {
    readerFailed(path, format, std::string("Open CASCADE: ") + e.GetMessageString());
  }
  return facts;
}

std::string utf8(const TCollection_ExtendedString& s) { return TCollection_AsciiString(s).ToCString(); }

std::string labelName(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (label.IsNull() || !label.FindAttribute(TDataStd_Name::GetID(), name)) return "";
  return utf8(name->Get());
}

using Colour = std::array<float, 3>;

std::optional<Colour> labelColour(const Handle(XCAFDoc_ColorTool)& colours, const TDF_Label& label) {
  Quantity_Color c;
  for (XCAFDoc_ColorType type : {XCAFDoc_ColorSurf, XCAFDoc_ColorGen})
    if (colours->GetColor(label, type, c)) {
      // CAD files and asmplan's colours ("#rrggbb") are sRGB; Quantity_Color holds linear RGB.
      double r = 0, g = 0, b = 0;
      c.Values(r, g, b, Quantity_TOC_sRGB);
      return Colour{static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)};
    }
  return std::nullopt;
}

// The colour of a shape's first coloured sub-shape (translators often put a
// part's colour on its solid rather than on the part).
std::optional<Colour> subShapeColour(const Handle(XCAFDoc_ColorTool)& colours, const TDF_Label& shape) {
  TDF_LabelSequence subs;
  XCAFDoc_ShapeTool::GetSubShapes(shape, subs);
  for (int i = 1; i <= subs.Length(); ++i)
    if (auto c = labelColour(colours, subs.Value(i))) return c;
  return std::nullopt;
}

// Names for the command line: the separators + | , and spaces become _.
std::string cleanName(std::string s, const std::string& fallback) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  s.erase(0, std::min(s.size(), s.find_first_not_of(" \t\r\n")));
  if (s.empty()) return fallback;
  for (char& c : s)
    if (c == '+' || c == '|' || c == ',' || std::isspace(static_cast<unsigned char>(c))) c = '_';
  return s;
}

// Merges the vertices of a mesh that lie within `tolerance` of each other
// (the nodes that two faces' triangulations share along an edge), and drops
// the triangles that collapse (at poles and degenerate edges).
void weld(TriangleMesh& m, double tolerance) {
  struct CellHash {
    std::size_t operator()(const std::array<long long, 3>& k) const {
      auto u = [](long long x) { return static_cast<std::uint64_t>(x); };  // wraps; signed overflow would not
      return static_cast<std::size_t>(u(k[0]) * 73856093u ^ u(k[1]) * 19349663u ^ u(k[2]) * 83492791u);
    }
  };
  std::unordered_map<std::array<long long, 3>, std::vector<std::uint32_t>, CellHash> cells;
  std::vector<Eigen::Vector3d> kept;
  std::vector<std::uint32_t> index(m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d& p = m.vertices[i];
    if (!p.allFinite()) {  // kept apart, to be refused with its coordinate
      index[i] = static_cast<std::uint32_t>(kept.size());
      kept.push_back(p);
      continue;
    }
    const std::array<long long, 3> cell{static_cast<long long>(std::floor(p.x() / tolerance)),
                                        static_cast<long long>(std::floor(p.y() / tolerance)),
                                        static_cast<long long>(std::floor(p.z() / tolerance))};
    std::int64_t found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx)
      for (long long dy = -1; dy <= 1 && found < 0; ++dy)
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto c = cells.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (c == cells.end()) continue;
          for (std::uint32_t k : c->second)
            if ((kept[k] - p).norm() <= tolerance) {
              found = k;
              break;
            }
        }
    if (found < 0) {
      found = static_cast<std::int64_t>(kept.size());
      kept.push_back(p);
      cells[cell].push_back(static_cast<std::uint32_t>(found));
    }
    index[i] = static_cast<std::uint32_t>(found);
  }
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangles.reserve(m.triangles.size());
  for (const auto& t : m.triangles) {
    const std::array<std::uint32_t, 3> u{index[t[0]], index[t[1]], index[t[2]]};
    if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2]) triangles.push_back(u);
  }
  m.vertices = std::move(kept);
  m.triangles = std::move(triangles);
}

// The bodies of a shape, for a format without assemblies (IGES): the
// members of its compounds, down to solids, shells and compounds of faces
// only (a body of trimmed surfaces); the loose faces of a compound that
// holds other members too are one body.
void collectBodies(const TopoDS_Shape& shape, std::vector<TopoDS_Shape>& out) {
  if (shape.ShapeType() != TopAbs_COMPOUND) {
    out.push_back(shape);
    return;
  }
  std::vector<TopoDS_Shape> members, faces;
  for (TopoDS_Iterator it(shape); it.More(); it.Next())
    (it.Value().ShapeType() == TopAbs_FACE ? faces : members).push_back(it.Value());
  if (members.empty()) {
    out.push_back(shape);
    return;
  }
  for (const auto& m : members) collectBodies(m, out);
  if (!faces.empty()) {
    TopoDS_Compound loose;
    BRep_Builder builder;
    builder.MakeCompound(loose);
    for (const auto& f : faces) builder.Add(loose, f);
    out.push_back(loose);
  }
}

// A shape of the document meshed once, in its label's frame, for all its
// instances.
struct MeshedShape {
  TriangleMesh mesh;
  int faces = 0, emptyFaces = 0;
};

// Appends the triangles of every face of `shape` to `out`, the winding
// flipped on reversed faces so that the surface faces outward.
void appendFaces(const TopoDS_Shape& shape, TriangleMesh& out, MeshedShape& stats) {
  for (TopExp_Explorer faces(shape, TopAbs_FACE); faces.More(); faces.Next()) {
    const TopoDS_Face& face = TopoDS::Face(faces.Current());
    ++stats.faces;
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull() || tri->NbTriangles() == 0) {
      ++stats.emptyFaces;
      continue;
    }
    const gp_Trsf& trsf = loc.Transformation();
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (int i = 1; i <= tri->NbNodes(); ++i) {
      const gp_Pnt p = tri->Node(i).Transformed(trsf);
      out.vertices.emplace_back(p.X(), p.Y(), p.Z());
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int i = 1; i <= tri->NbTriangles(); ++i) {
      int a = 0, b = 0, c = 0;
      tri->Triangle(i).Get(a, b, c);
      if (reversed) std::swap(b, c);
      out.triangles.push_back({base + static_cast<std::uint32_t>(a - 1), base + static_cast<std::uint32_t>(b - 1),
                               base + static_cast<std::uint32_t>(c - 1)});
    }
  }
}

// Faces that belong to no solid (IGES trimmed surfaces, STEP surface models)
// share no edges: sewing gives them common edges, so that their meshes join,
// and a sewn closed shell becomes a solid facing outward.
TopoDS_Shape sewLooseFaces(const TopoDS_Shape& shape, double tolerance) {
  BRepBuilderAPI_Sewing sewing(tolerance);
  int loose = 0;
  for (TopExp_Explorer f(shape, TopAbs_FACE, TopAbs_SOLID); f.More(); f.Next(), ++loose) sewing.Add(f.Current());
  if (loose == 0) return TopoDS_Shape();
  sewing.Perform();
  TopoDS_Compound result;
  BRep_Builder builder;
  builder.MakeCompound(result);
  for (TopExp_Explorer s(sewing.SewedShape(), TopAbs_SHELL); s.More(); s.Next()) {
    const TopoDS_Shell& shell = TopoDS::Shell(s.Current());
    if (BRep_Tool::IsClosed(shell)) {
      ShapeFix_Solid fix;
      builder.Add(result, fix.SolidFromShell(shell));
    } else {
      builder.Add(result, shell);
    }
  }
  for (TopExp_Explorer f(sewing.SewedShape(), TopAbs_FACE, TopAbs_SHELL); f.More(); f.Next()) builder.Add(result, f.Current());
  return result;
}

// The chordal deflection of a shape, in its units (`mm` millimetres each):
// 0.02 mm, so that the meshes of two touching faces, each up to the
// deflection off its exact surface, stay within a 0.1 mm contact tolerance;
// finer on shapes smaller than 20 mm (1e-3 of their diagonal).
double deflectionFor(const TopoDS_Shape& shape, double mm) {
  Bnd_Box box;
  BRepBndLib::Add(shape, box, false);
  const double fixed = 0.02 / mm;
  if (box.IsVoid()) return fixed;
  return std::clamp(1e-3 * std::sqrt(box.SquareExtent()), 1e-4 / mm, fixed);
}

MeshedShape meshShape(const TopoDS_Shape& shape, double mm) {
  MeshedShape result;
  const double deflection = deflectionFor(shape, mm);
  const TopoDS_Shape sewn = sewLooseFaces(shape, std::min(0.01 / mm, 10 * deflection));
  IMeshTools_Parameters params;
  params.Deflection = deflection;
  params.Angle = 0.25;
  params.InParallel = false;  // on the caller's thread: the planner keeps the cores busy itself
  // Each solid (and each sewn shell) is welded on its own: solids of one part
  // that touch stay separate closed surfaces instead of sharing edges.
  const double weldTolerance = std::max(1e-9, 1e-3 * deflection);
  auto add = [&](const TopoDS_Shape& piece) {
    TriangleMesh m;
    appendFaces(piece, m, result);
    weld(m, weldTolerance);
    const auto base = static_cast<std::uint32_t>(result.mesh.vertices.size());
    result.mesh.vertices.insert(result.mesh.vertices.end(), m.vertices.begin(), m.vertices.end());
    for (const auto& t : m.triangles) result.mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  };
  // The mesher stores each face's triangulation in the shape itself.
  BRepMesh_IncrementalMesh solids(shape, params);
  for (TopExp_Explorer s(shape, TopAbs_SOLID); s.More(); s.Next()) add(s.Current());
  if (!sewn.IsNull()) {
    BRepMesh_IncrementalMesh loose(sewn, params);
    for (TopoDS_Iterator it(sewn); it.More(); it.Next()) add(it.Value());
  }
  return result;
}

// Walks the document's assembly tree: each leaf instance becomes a part at
// its composed location; each inner node below the root a subassembly.
class TreeReader {
 public:
  // `mm`: the document's length unit in millimetres (1 unless a translator
  // kept another); `unnamedIds`: instance names that are ids; `bodies`:
  // whether a shape's bodies are parts (IGES, which keeps no assembly).
  TreeReader(const std::string& path, const Handle(TDocStd_Document)& doc, double mm,
             const std::set<std::string>& unnamedIds, bool bodies, const MeshLimits& limits, CadAssembly& out)
      : path_(path),
        mm_(mm),
        unnamedIds_(unnamedIds),
        bodies_(bodies),
        shapes_(XCAFDoc_DocumentTool::ShapeTool(doc->Main())),
        colours_(XCAFDoc_DocumentTool::ColorTool(doc->Main())),
        limits_(limits),
        out_(out) {}

  void read() {
    TDF_LabelSequence roots;
    shapes_->GetFreeShapes(roots);
    if (roots.Length() == 0) noShapes(path_);
    // One assembly at the top is the product itself, not a subassembly.
    if (roots.Length() == 1 && XCAFDoc_ShapeTool::IsAssembly(roots.Value(1))) {
      const TDF_Label root = roots.Value(1);
      if (std::string n = cleanName(labelName(root), ""); !n.empty()) out_.name = n;
      children(root, gp_Trsf(), -1, std::nullopt);
    } else {
      if (roots.Length() == 1)
        if (std::string n = cleanName(labelName(roots.Value(1)), ""); !n.empty()) out_.name = n;
      for (int i = 1; i <= roots.Length(); ++i) node(roots.Value(i), roots.Value(i), gp_Trsf(), -1, std::nullopt);
    }
  }

 private:
  // The components of an assembly, each placed by its location in the
  // assembly's frame.
  void children(const TDF_Label& assembly, const gp_Trsf& frame, int parent, const std::optional<Colour>& inherited) {
    const gp_Trsf inside = frame * XCAFDoc_ShapeTool::GetShape(assembly).Location().Transformation();
    TDF_LabelSequence components;
    XCAFDoc_ShapeTool::GetComponents(assembly, components);
    for (int i = 1; i <= components.Length(); ++i) {
      const TDF_Label component = components.Value(i);
      TDF_Label referred;
      if (!XCAFDoc_ShapeTool::GetReferredShape(component, referred)) continue;
      node(component, referred, inside * XCAFDoc_ShapeTool::GetLocation(component).Transformation(), parent, inherited);
    }
  }

  // An instance (`instance` is the component, or the free shape itself) of
  // the shape `shape`, at `frame`.
  void node(const TDF_Label& instance, const TDF_Label& shape, const gp_Trsf& frame, int parent,
            const std::optional<Colour>& inherited) {
    std::optional<Colour> colour = labelColour(colours_, instance);
    std::string name = labelName(instance);
    if (instance != shape && (name.empty() || unnamedIds_.count(name))) name = labelName(shape);
    if (XCAFDoc_ShapeTool::IsAssembly(shape)) {
      if (!colour) colour = labelColour(colours_, shape);
      const int index = static_cast<int>(out_.subassemblies.size());
      out_.subassemblies.push_back({unique(cleanName(name, "subassembly")), {}, parent});
      const std::size_t firstPart = out_.parts.size();
      children(shape, frame, index, colour ? colour : inherited);
      // Every part read since belongs to it (and to its ancestors, which
      // collect them when they finish).
      for (std::size_t p = firstPart; p < out_.parts.size(); ++p) out_.subassemblies[index].parts.push_back(static_cast<int>(p));
      return;
    }
    if (!colour) colour = labelColour(colours_, shape);
    TCollection_AsciiString entry;
    TDF_Tool::Entry(shape, entry);
    const TopoDS_Shape whole = XCAFDoc_ShapeTool::GetShape(shape);
    std::vector<TopoDS_Shape> pieces;
    if (bodies_ && !whole.IsNull()) collectBodies(whole, pieces);
    if (pieces.size() <= 1) {
      if (!colour) colour = subShapeColour(colours_, shape);
      part(entry.ToCString(), whole, cleanName(name, "part"), frame, colour ? colour : inherited);
      return;
    }
    // An IGES file's bodies: named only if they have a label of their own.
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      TDF_Label sub;
      std::string pieceName;
      if (shapes_->FindSubShape(shape, pieces[k], sub)) pieceName = labelName(sub);
      std::optional<Colour> pieceColour = bodyColour(pieces[k]);
      if (!pieceColour) pieceColour = colour ? colour : inherited;
      part(std::string(entry.ToCString()) + "/" + std::to_string(k), pieces[k], cleanName(pieceName, "part"), frame,
           pieceColour);
    }
  }

  void part(const std::string& key, const TopoDS_Shape& shape, const std::string& name, const gp_Trsf& frame,
            const std::optional<Colour>& colour) {
    const int index = meshed(key, shape, name);
    if (index < 0) {
      out_.warnings.push_back(name + ": skipped: its shape has no faces (only points, curves or nothing)");
      return;
    }
    CadPart p;
    p.name = unique(name);
    p.shape = index;
    p.colour = colour;
    p.mesh = placed(meshes_[static_cast<std::size_t>(index)].mesh, frame, p.name);
    out_.parts.push_back(std::move(p));
  }

  // The colour of a body without a label: its own, else its first coloured face's.
  std::optional<Colour> bodyColour(const TopoDS_Shape& body) {
    Quantity_Color c;
    auto found = [&](const TopoDS_Shape& s) {
      return colours_->GetColor(s, XCAFDoc_ColorSurf, c) || colours_->GetColor(s, XCAFDoc_ColorGen, c);
    };
    bool ok = found(body);
    for (TopExp_Explorer f(body, TopAbs_FACE); !ok && f.More(); f.Next()) ok = found(f.Current());
    if (!ok) return std::nullopt;
    double r = 0, g = 0, b = 0;
    c.Values(r, g, b, Quantity_TOC_sRGB);
    return Colour{static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)};
  }

  // The index of the shape's mesh, meshing it at its first instance; -1 when
  // it has no faces.
  int meshed(const std::string& key, const TopoDS_Shape& s, const std::string& name) {
    const auto known = index_.find(key);
    if (known != index_.end()) return known->second;
    int index = -1;
    if (!s.IsNull() && TopExp_Explorer(s, TopAbs_FACE).More()) {
      MeshedShape m = meshShape(s, mm_);
      if (m.mesh.triangles.empty())
        throw InputError(path_, name, "meshing its " + std::to_string(m.faces) +
                                          " faces gave no triangles: its surfaces are broken; repair the part in the CAD tool");
      if (m.mesh.triangles.size() > limits_.maxTriangles)
        throw InputError(path_, name, "its mesh has " + std::to_string(m.mesh.triangles.size()) +
                                          " triangles, more than the limit of " + std::to_string(limits_.maxTriangles) +
                                          ": simplify the part in the CAD tool");
      if (m.emptyFaces > 0)
        out_.warnings.push_back(name + ": " + std::to_string(m.emptyFaces) + " of its " + std::to_string(m.faces) +
                                " faces gave no triangles: its mesh has holes");
      index = static_cast<int>(meshes_.size());
      meshes_.push_back(std::move(m));
    }
    index_.emplace(key, index);
    return index;
  }

  // The shape's mesh at the instance's location, in millimetres; a mirroring
  // location turns the triangles inside out, so their winding is flipped back.
  TriangleMesh placed(const TriangleMesh& local, const gp_Trsf& frame, const std::string& name) const {
    TriangleMesh m = local;
    double largest = 0;
    for (auto& v : m.vertices) {
      gp_Pnt p(v.x(), v.y(), v.z());
      p.Transform(frame);
      v = mm_ * Eigen::Vector3d(p.X(), p.Y(), p.Z());
      largest = std::isfinite(largest) && v.allFinite() ? std::max(largest, v.cwiseAbs().maxCoeff()) : INFINITY;
    }
    if (!(largest <= limits_.maxCoordinate))
      throw InputError(path_, name, "a coordinate of " + number(largest) + " mm, beyond " + number(limits_.maxCoordinate) +
                                        " mm: a unit or export error");
    if (frame.IsNegative())
      for (auto& t : m.triangles) std::swap(t[1], t[2]);
    return m;
  }

  // Names are unique among parts and subassemblies: a repeat gets _2, _3, ...
  std::string unique(const std::string& name) {
    std::string candidate = name;
    for (int k = 2; taken_.count(candidate); ++k) candidate = name + "_" + std::to_string(k);
    taken_.insert(candidate);
    return candidate;
  }

  const std::string& path_;
  double mm_;
  const std::set<std::string>& unnamedIds_;
  bool bodies_;
  Handle(XCAFDoc_ShapeTool) shapes_;
  Handle(XCAFDoc_ColorTool) colours_;
  const MeshLimits& limits_;
  CadAssembly& out_;
  std::map<std::string, int> index_;  // label entry -> index into meshes_, -1 without faces
  std::vector<MeshedShape> meshes_;
  std::set<std::string> taken_;
};

// A subassembly whose instances all had no faces holds no part: it is left
// out (its subassemblies are empty too), the others' parents renumbered.
void dropEmptySubassemblies(CadAssembly& a) {
  std::vector<int> renumber(a.subassemblies.size(), -1);
  std::vector<CadSubassembly> kept;
  for (std::size_t i = 0; i < a.subassemblies.size(); ++i) {
    CadSubassembly s = a.subassemblies[i];
    if (s.parts.empty()) continue;
    s.parent = s.parent < 0 ? -1 : renumber[static_cast<std::size_t>(s.parent)];
    renumber[i] = static_cast<int>(kept.size());
    kept.push_back(std::move(s));
  }
  a.subassemblies = std::move(kept);
}

}  // namespace

bool isCadFile(const std::string& path) { return formatOf(path) != CadFormat::None; }

CadAssembly readCadAssembly(const std::string& path, const MeshLimits& limits) {
  checkFile(path, limits);
  static std::mutex translators;
  const std::lock_guard<std::mutex> lock(translators);
  silenceOpenCascade();
  const CadFormat format = formatOf(path);
  Document doc;
  CadAssembly out;
  const FileFacts facts = readDocument(path, format, doc.get());
  out.sourceUnit = facts.unit;
  out.name = cleanName(std::filesystem::path(path).stem().string(), "assembly");
  // The translators scaled to the document's millimetres; should one have
  // kept another unit, the document says so and the meshes are scaled.
  double mm = 1;
  if (!XCAFDoc_DocumentTool::GetLengthUnit(doc.get(), mm, UnitsMethods_LengthUnit_Millimeter) || !(mm > 0)) mm = 1;
  try {
    TreeReader(path, doc.get(), mm, facts.unnamedIds, format == CadFormat::Iges, limits, out).read();
  } catch (const Standard_Failure& e) {
    readerFailed(path, format, std::string("Open CASCADE: ") + e.GetMessageString());
  }
  dropEmptySubassemblies(out);
  if (out.parts.empty()) throw InputError(path, "", "no part of the file has faces (only points, curves or empty shapes)");
  return out;
}

}  // namespace asmplan
