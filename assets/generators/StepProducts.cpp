// Writes example CAD assemblies, built as solids with Open CASCADE and
// written through its XCAF document translators:
//   asmplan-make-step OUTDIR   -> OUTDIR/{simple.step, bracket.step, nested.step, simple.igs}
// simple.step  the simple product of concepts §7 (the same profiles as its
//              meshes), four named, coloured parts, AP214, mm;
// bracket.step a bracket bolted to a base plate by eight instances of ONE
//              bolt shape, AP203, mm;
// nested.step  a gearbox of nested subassemblies (housing > rotor), named at
//              every level, rotated and moved at every level, AP242, in metres;
// simple.igs   the simple product as IGES 5.3 trimmed surfaces (what most
//              CAD systems export), mm.
// The committed files in assets/products/step are this program's output.
// The header's time stamp and author are fixed, but OCCT's STEP writer
// orders the colours' entities by address, so runs differ in that order: a
// test reads the regenerated files back and compares the assemblies.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <APIHeaderSection_MakeHeader.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <IGESCAFControl_Writer.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Controller.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_Writer.hxx>
#include <StepData_StepModel.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS_Shape.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Trsf.hxx>

#include "assets/generators/SimpleProfiles.hpp"
#include "assets/generators/OutDirArgument.hpp"

namespace {

using asmplan::generators::Profile;

const double kPi = std::acos(-1.0);

// ---- solids -------------------------------------------------------------

// A closed (r, z) profile revolved about z: the simple product's parts.
TopoDS_Shape revolve(const Profile& profile) {
  BRepBuilderAPI_MakePolygon polygon;
  for (const auto& [r, z] : profile) polygon.Add(gp_Pnt(r, 0, z));
  polygon.Close();
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(polygon.Wire(), true);
  return BRepPrimAPI_MakeRevol(face, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2 * kPi).Shape();
}

TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

// A cylinder of radius r along `axis` from `base`, `length` long.
TopoDS_Shape cylinder(const gp_Pnt& base, const gp_Dir& axis, double r, double length) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(base, axis), r, length).Shape();
}

TopoDS_Shape cut(const TopoDS_Shape& solid, const std::vector<TopoDS_Shape>& tools) {
  TopTools_ListOfShape arguments, cutters;
  arguments.Append(solid);
  for (const auto& t : tools) cutters.Append(t);
  BRepAlgoAPI_Cut op;
  op.SetArguments(arguments);
  op.SetTools(cutters);
  op.Build();
  return op.Shape();
}

// A bolt in its own frame: a hexagonal head 9 mm across corners on z 0-3.5,
// over a shank of radius 2.5 down to z = -16.
TopoDS_Shape bolt() {
  BRepBuilderAPI_MakePolygon hexagon;
  for (int k = 0; k < 6; ++k) hexagon.Add(gp_Pnt(4.5 * std::cos(k * kPi / 3), 4.5 * std::sin(k * kPi / 3), 0));
  hexagon.Close();
  const TopoDS_Shape head =
      BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(hexagon.Wire(), true).Shape(), gp_Vec(0, 0, 3.5)).Shape();
  return BRepAlgoAPI_Fuse(head, cylinder(gp_Pnt(0, 0, -16), gp_Dir(0, 0, 1), 2.5, 16)).Shape();
}

gp_Trsf moved(double x, double y, double z) {
  gp_Trsf t;
  t.SetTranslation(gp_Vec(x, y, z));
  return t;
}

// A rotation by `degrees` about an axis through the origin, then a move.
gp_Trsf turned(const gp_Dir& axis, double degrees, double x = 0, double y = 0, double z = 0) {
  gp_Trsf r;
  r.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), axis), degrees * kPi / 180);
  return moved(x, y, z) * r;
}

Quantity_Color colour(unsigned rgb) {
  return Quantity_Color(((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0,
                        Quantity_TOC_sRGB);
}

// ---- the document -------------------------------------------------------

// An XCAF document being built: named shapes, assemblies of named
// components at locations, colours.
class Assembly {
 public:
  explicit Assembly(const std::string& name) {
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc_);
    XCAFDoc_DocumentTool::SetLengthUnit(doc_, 1.0, UnitsMethods_LengthUnit_Millimeter);  // the solids are in mm
    shapes_ = XCAFDoc_DocumentTool::ShapeTool(doc_->Main());
    // Otherwise new labels get names such as "=>[0:1:1:2]", which the STEP
    // writer puts into the file for instances without a name of their own.
    XCAFDoc_ShapeTool::SetAutoNaming(false);
    colours_ = XCAFDoc_DocumentTool::ColorTool(doc_->Main());
    root_ = group(name);
  }
  ~Assembly() { XCAFApp_Application::GetApplication()->Close(doc_); }
  Assembly(const Assembly&) = delete;
  Assembly& operator=(const Assembly&) = delete;

  TDF_Label root() const { return root_; }

  // A part's shape, once for all its instances.
  TDF_Label shape(const std::string& name, const TopoDS_Shape& solid, unsigned rgb) {
    if (!BRepCheck_Analyzer(solid).IsValid()) throw std::runtime_error(name + ": the solid is not valid");
    const TDF_Label label = shapes_->AddShape(solid, false);
    TDataStd_Name::Set(label, name.c_str());
    colours_->SetColor(label, colour(rgb), XCAFDoc_ColorSurf);
    return label;
  }
  // An assembly (empty until components are added).
  TDF_Label group(const std::string& name) {
    const TDF_Label label = shapes_->NewShape();
    TDataStd_Name::Set(label, name.c_str());
    return label;
  }
  // An instance of `what` in `into` at `where`; without a name it shows the
  // shape's name.
  void add(const TDF_Label& into, const TDF_Label& what, const gp_Trsf& where, const std::string& name = "") {
    const TDF_Label component = shapes_->AddComponent(into, what, TopLoc_Location(where));
    if (!name.empty()) TDataStd_Name::Set(component, name.c_str());
  }

  // `schema`: AP203, AP214IS or AP242DIS; `unit`: MM, M, IN...
  bool writeStep(const std::filesystem::path& file, const char* schema, const char* unit) {
    shapes_->UpdateAssemblies();
    Interface_Static::SetCVal("write.step.schema", schema);
    Interface_Static::SetCVal("write.step.unit", unit);
    STEPCAFControl_Writer writer;
    writer.SetNameMode(true);
    writer.SetColorMode(true);
    writer.SetLayerMode(false);
    if (!writer.Transfer(doc_, STEPControl_AsIs)) return false;
    // The header would name the author and the time of writing: fixed here,
    // so that the file depends on its content only.
    APIHeaderSection_MakeHeader header(writer.ChangeWriter().Model());
    header.SetName(new TCollection_HAsciiString(file.filename().string().c_str()));
    header.SetTimeStamp(new TCollection_HAsciiString("2024-01-01T00:00:00"));
    header.SetAuthorValue(1, new TCollection_HAsciiString("asmplan-make-step"));
    header.SetOrganizationValue(1, new TCollection_HAsciiString("asmplan"));
    header.SetAuthorisation(new TCollection_HAsciiString(""));
    return writer.Write(file.string().c_str()) == IFSelect_RetDone;
  }

  bool writeIges(const std::filesystem::path& file) {
    shapes_->UpdateAssemblies();
    Interface_Static::SetCVal("write.iges.unit", "MM");
    Interface_Static::SetIVal("write.iges.brep.mode", 0);  // trimmed surfaces (144), as CAD systems export
    IGESCAFControl_Writer writer;
    writer.SetNameMode(true);
    writer.SetColorMode(true);
    writer.SetLayerMode(false);
    if (!writer.Transfer(doc_)) return false;
    IGESData_GlobalSection g = writer.Model()->GlobalSection();
    g.SetFileName(new TCollection_HAsciiString(file.filename().string().c_str()));
    g.SetDate(new TCollection_HAsciiString("20240101.000000"));
    g.SetLastChangeDate(new TCollection_HAsciiString("20240101.000000"));
    g.SetAuthorName(new TCollection_HAsciiString("asmplan-make-step"));
    g.SetCompanyName(new TCollection_HAsciiString("asmplan"));
    writer.Model()->SetGlobalSection(g);
    return writer.Write(file.string().c_str());
  }

 private:
  Handle(TDocStd_Document) doc_;
  Handle(XCAFDoc_ShapeTool) shapes_;
  Handle(XCAFDoc_ColorTool) colours_;
  TDF_Label root_;
};

// ---- the products -------------------------------------------------------

// The simple product (concepts §7): the parts as the meshes of
// assets/products/simple, the cap placed at z = 90 by its instance.
void simpleProduct(Assembly& a) {
  using namespace asmplan::generators;
  // The instances are named too: the IGES writer of OCCT 7.6 crashes on an
  // instance without a name.
  const gp_Trsf here;
  a.add(a.root(), a.shape("cap", revolve(kCapProfile), 0xc8402f), moved(0, 0, kCapHeight), "cap");
  a.add(a.root(), a.shape("stick", revolve(kStickProfile), 0xe0b050), here, "stick");
  a.add(a.root(), a.shape("receptacle", revolve(kReceptacleProfile), 0x7d8fa3), here, "receptacle");
  a.add(a.root(), a.shape("handle", revolve(kHandleProfile), 0x3c3c46), here, "handle");
}

// The bolt holes, four along each long side of the bracket.
std::vector<gp_Pnt> boltPositions() {
  std::vector<gp_Pnt> at;
  for (double y : {-20.0, 20.0})
    for (double x : {-45.0, -15.0, 15.0, 45.0}) at.emplace_back(x, y, 0);
  return at;
}

// A base plate (z -10..0, holes of the bolts' radius: the thread holds them),
// a bracket plate on it (z 0..8, clearance holes of radius 2.75), and eight
// instances of one bolt, heads on the bracket, each turned differently.
void bracketProduct(Assembly& a) {
  std::vector<TopoDS_Shape> tapped, clearance;
  for (const gp_Pnt& p : boltPositions()) {
    tapped.push_back(cylinder(gp_Pnt(p.X(), p.Y(), -11), gp_Dir(0, 0, 1), 2.5, 12));
    clearance.push_back(cylinder(gp_Pnt(p.X(), p.Y(), -1), gp_Dir(0, 0, 1), 2.75, 10));
  }
  a.add(a.root(), a.shape("base", cut(box(-80, -50, -10, 80, 50, 0), tapped), 0x6e7378), gp_Trsf());
  a.add(a.root(), a.shape("bracket", cut(box(-60, -30, 0, 60, 30, 8), clearance), 0x2f6db5), gp_Trsf());
  const TDF_Label b = a.shape("bolt", bolt(), 0xb0b4b8);
  int k = 0;
  for (const gp_Pnt& p : boltPositions()) a.add(a.root(), b, turned(gp_Dir(0, 0, 1), 7.5 * k++, p.X(), p.Y(), 8));
}

// A gearbox: a housing subassembly (a casing, and a rotor subassembly of a
// shaft and two wheels of one shape) and a cover. The shaft is made along z
// and turned onto the rotor's x axis; the housing is turned 90 degrees about
// z and moved to x = 200, so every level's location matters.
void nestedProduct(Assembly& a) {
  // In the housing's frame: a box 100 x 80 x 80 with a cavity open at the top
  // and, in each end wall, a slot open at the top whose round bottom holds
  // the shaft, along x at z = 40: the rotor is lowered in, then the cover
  // laid on (a closed bore would leave the wheels no way in).
  const TopoDS_Shape casing =
      cut(box(-50, -40, 0, 50, 40, 80), {box(-45, -35, 5, 45, 35, 81), cylinder(gp_Pnt(-51, 0, 40), gp_Dir(1, 0, 0), 5, 102),
                                         box(-51, -5, 40, 51, 5, 81)});
  const TopoDS_Shape shaft = cylinder(gp_Pnt(0, 0, -60), gp_Dir(0, 0, 1), 5, 120);
  const TopoDS_Shape wheel = cut(cylinder(gp_Pnt(0, 0, -5), gp_Dir(0, 0, 1), 25, 10),
                                 {cylinder(gp_Pnt(0, 0, -6), gp_Dir(0, 0, 1), 5, 12)});
  // The cover lies on the casing, in the gearbox's frame (the housing turned).
  const TopoDS_Shape cover = box(160, -50, 80, 240, 50, 85);

  const TDF_Label rotor = a.group("rotor");
  const gp_Dir y(0, 1, 0);
  a.add(rotor, a.shape("shaft", shaft, 0x9a9a9a), turned(y, 90));
  const TDF_Label w = a.shape("wheel", wheel, 0xd08a2c);
  a.add(rotor, w, turned(y, 90, -20, 0, 0), "front wheel");
  a.add(rotor, w, turned(y, 90, 20, 0, 0), "back wheel");

  const TDF_Label housing = a.group("housing");
  a.add(housing, a.shape("casing", casing, 0x47627a), gp_Trsf());
  a.add(housing, rotor, moved(0, 0, 40), "rotor");
  a.add(a.root(), housing, turned(gp_Dir(0, 0, 1), 90, 200, 0, 0), "housing");
  a.add(a.root(), a.shape("cover", cover, 0x8fb3c9), gp_Trsf());
}

}  // namespace

int main(int argc, char** argv) {
  int exitCode = 0;
  const auto outDir = asmplan::generators::outDirArgument(argc, argv, "asmplan-make-step", exitCode);
  if (!outDir) return exitCode;
  // Open CASCADE's translators report on standard output; only errors matter here.
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  // The translators' settings (write.step.unit, ...) exist once their
  // controllers are initialised; setting one before is silently ignored.
  STEPCAFControl_Controller::Init();
  IGESControl_Controller::Init();
  const std::filesystem::path dir = *outDir;
  std::filesystem::create_directories(dir);
  try {
    bool ok = true;
    {
      Assembly a("simple");
      simpleProduct(a);
      ok = ok && a.writeStep(dir / "simple.step", "AP214IS", "MM") && a.writeIges(dir / "simple.igs");
    }
    {
      Assembly a("bracket");
      bracketProduct(a);
      ok = ok && a.writeStep(dir / "bracket.step", "AP203", "MM");
    }
    {
      Assembly a("gearbox");
      nestedProduct(a);
      ok = ok && a.writeStep(dir / "nested.step", "AP242DIS", "M");
    }
    if (!ok) {
      std::cerr << "asmplan-make-step: a file could not be written into " << dir << "\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "asmplan-make-step: " << e.what() << "\n";
    return 1;
  } catch (const Standard_Failure& e) {
    std::cerr << "asmplan-make-step: Open CASCADE: " << e.GetMessageString() << "\n";
    return 1;
  }
  return 0;
}
