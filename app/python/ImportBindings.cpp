// asmplan.import_meshes(source, out): a product folder from a folder of
// meshes or a manifest (core/io/ProductImport), written as `asmplan import`
// writes it (core/io/ImportedFolder), and loaded back as a Product. Its
// liaisons are guesses from the contacts, each with its evidence. A STEP or
// IGES file is read by the extension asmplan._cad (Open CASCADE), loaded at
// the first one.
#include <filesystem>

#include <pybind11/stl.h>

#include "app/python/Bindings.hpp"
#include "app/python/Handles.hpp"
#include "core/io/ImportedFolder.hpp"
#include "core/io/ProductLoader.hpp"
#include "core/support/FileKinds.hpp"
#include "core/support/InputError.hpp"
#include "core/support/WorkerThreads.hpp"

namespace py = pybind11;

namespace asmplan::python {

void bindImport(py::module_& m) {
  m.def(
      "import_meshes",
      [](const std::string& source, const std::string& out, const std::string& name, double tolerance,
         const std::string& units, bool flatten, bool stability, bool replace, unsigned threads) {
        namespace fs = std::filesystem;
        if (fs::exists(out) && !replace)
          throw InputError(out, "out",  // the command line's message (docs/errors.md), with Python's argument
                           std::string("already exists: give a new folder, or ") + "replace=True" + " (nothing was changed)");
        if (fs::exists(out) && !fs::exists(fs::path(out) / "product.json"))
          throw InputError(out, "out", "is not a product folder (no product.json): not replaced");
        ImportOptions o;
        o.name = name;
        o.tolerance = tolerance;
        o.units = units;
        o.flatten = flatten;
        o.stability = stability;
        o.threads = threads ? threads : machineThreads();
        if (isCadFileName(source)) {
          using Reader = CadAssembly (*)(const std::string&);
          const auto capsule = py::module_::import("asmplan._cad").attr("reader")().cast<py::capsule>();
          const auto read = reinterpret_cast<Reader>(capsule.get_pointer());
          o.readCad = [read](const std::string& file) { return read(file); };
        }
        auto h = std::make_shared<ProductHandle>();
        h->threads = threads;
        {
          py::gil_scoped_release released;
          const ImportedProduct imported = importProduct(source, o);
          writeImportedProduct(imported, out, out, "out");
          h->product = std::make_shared<const Product>(loadProduct(out));
        }
        return h;
      },
      py::arg("source"), py::arg("out"), py::arg("name") = "", py::arg("tolerance") = 0.0, py::arg("units") = "",
      py::arg("flatten") = false, py::arg("stability") = true, py::arg("replace") = false, py::arg("threads") = 0,
      "Imports a folder of meshes (or a manifest listing them, one multi-mesh file, a STEP or IGES file) into the "
      "product folder `out`, as `asmplan import` does: liaisons from contacts, fasteners, fits, a gravity direction; "
      "a CAD file's subassemblies declared unless flatten; returns the product. tolerance: the contact tolerance (0: "
      "from the product's size); units: the meshes' (mm, cm, m, in).");
}

}  // namespace asmplan::python
