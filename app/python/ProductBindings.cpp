// asmplan.load(path), asmplan.synthetic(spec) and the Product they give:
// its parts, liaisons and declared subassemblies as Python objects.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "app/python/Bindings.hpp"
#include "app/python/Handles.hpp"
#include "app/python/PythonValues.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/model/Synthetic.hpp"
#include "core/support/WorkerThreads.hpp"

namespace py = pybind11;

namespace asmplan::python {

const std::shared_ptr<const ProductAnalysis>& ProductHandle::analysed() {
  if (!analysis) {
    py::gil_scoped_release released;
    analysis = std::make_shared<const ProductAnalysis>(*product, threads ? threads : machineThreads());
  }
  return analysis;
}

namespace {

struct PartView {
  int index;
  std::string name, meshFile;
  Eigen::Matrix4d pose;
  std::array<float, 3> colour;
};

struct LiaisonView {
  int a, b;
  std::string nameA, nameB, joint, operation;
};

std::map<std::string, std::vector<std::string>> namedSets(const Product& p, const std::vector<NamedPartSet>& sets) {
  std::map<std::string, std::vector<std::string>> out;
  for (const auto& s : sets) out[s.name] = partNames(p, s.parts);
  return out;
}

std::shared_ptr<ProductHandle> handle(Product p, unsigned threads) {
  auto h = std::make_shared<ProductHandle>();
  h->product = std::make_shared<const Product>(std::move(p));
  h->threads = threads;
  return h;
}

}  // namespace

ProductClass bindProduct(py::module_& m) {
  py::class_<PartView>(m, "Part", "a part: its name, mesh file and pose in the assembled product")
      .def_readonly("index", &PartView::index)
      .def_readonly("name", &PartView::name)
      .def_readonly("mesh_file", &PartView::meshFile, "as written in product.json (empty without geometry)")
      .def_readonly("pose", &PartView::pose, "4x4: the part's frame to the product's")
      .def_readonly("colour", &PartView::colour)
      .def("__repr__", [](const PartView& v) { return "<asmplan.Part " + std::to_string(v.index) + " " + v.name + ">"; });
  py::class_<LiaisonView>(m, "Liaison", "a liaison: two parts in contact, its joint and operation")
      .def_readonly("a", &LiaisonView::a)
      .def_readonly("b", &LiaisonView::b)
      .def_property_readonly("parts", [](const LiaisonView& v) { return py::make_tuple(v.nameA, v.nameB); })
      .def_readonly("joint", &LiaisonView::joint)
      .def_readonly("operation", &LiaisonView::operation)
      .def("__repr__", [](const LiaisonView& v) { return "<asmplan.Liaison " + v.nameA + "-" + v.nameB + " " + v.joint + ">"; });

  ProductClass product(m, "Product",
                                                                     "a product: parts, liaisons, declarations");
  product.def_property_readonly("name", [](const ProductHandle& h) { return h.product->name; })
      .def_property_readonly("units", [](const ProductHandle& h) { return h.product->units; })
      .def_property_readonly("source", [](const ProductHandle& h) { return h.product->sourceFile; })
      .def_property_readonly("has_geometry", [](const ProductHandle& h) { return h.product->hasGeometry; })
      .def_property_readonly("part_names",
                             [](const ProductHandle& h) {
                               std::vector<std::string> out;
                               for (const auto& part : h.product->parts) out.push_back(part.name);
                               return out;
                             })
      .def_property_readonly("parts",
                             [](const ProductHandle& h) {
                               std::vector<PartView> out;
                               for (std::size_t i = 0; i < h.product->parts.size(); ++i) {
                                 const Part& part = h.product->parts[i];
                                 out.push_back({static_cast<int>(i), part.name, part.meshFile, part.pose.matrix(), part.colour});
                               }
                               return out;
                             })
      .def_property_readonly("liaisons",
                             [](const ProductHandle& h) {
                               const Product& p = *h.product;
                               std::vector<LiaisonView> out;
                               for (const Liaison& l : p.liaisons)
                                 out.push_back({l.a, l.b, p.parts[static_cast<std::size_t>(l.a)].name,
                                                p.parts[static_cast<std::size_t>(l.b)].name,
                                                std::string(jointTypeName(l.joint.type)),
                                                p.operations[static_cast<std::size_t>(l.operation)].name});
                               return out;
                             })
      .def_property_readonly("subassemblies", [](const ProductHandle& h) { return namedSets(*h.product, h.product->subassemblies); },
                             "the declared subassemblies: name -> part names")
      .def_property_readonly("interchangeable",
                             [](const ProductHandle& h) { return namedSets(*h.product, h.product->interchangeable); },
                             "the declared groups of interchangeable parts: name -> part names")
      .def_property_readonly("warnings", [](const ProductHandle& h) { return h.product->warnings; })
      .def("__len__", [](const ProductHandle& h) { return h.product->partCount(); })
      .def("__repr__", [](const ProductHandle& h) {
        return "<asmplan.Product " + h.product->name + ": " + std::to_string(h.product->partCount()) + " parts>";
      });

  m.def(
      "load",
      [](const std::string& path, unsigned threads) {
        Product p;
        {
          py::gil_scoped_release released;
          p = loadProduct(path);
        }
        return handle(std::move(p), threads);
      },
      py::arg("path"), py::arg("threads") = 0,
      "Loads a product folder (or its product.json); threads: for its blocking relation and graph (0: the machine's).");
  m.def(
      "synthetic", [](const std::string& spec, unsigned threads) { return handle(syntheticProduct(spec), threads); },
      py::arg("spec"), py::arg("threads") = 0,
      "A synthetic family, as the command line's --synthetic: complete:N, chain:N, star:N, random:N:DEGREE:SEED.");
  return product;
}

}  // namespace asmplan::python
