// asmplan._cad: the STEP and IGES reader of the Python module (Open
// CASCADE, core/io/CadAssembly), a third extension that import_meshes loads
// only for a CAD file, so that `import asmplan` does not load Open CASCADE.
// It hands the reader over as a capsule holding its function.
#include <pybind11/pybind11.h>

#include "core/io/CadAssembly.hpp"

namespace {

asmplan::CadAssembly readCad(const std::string& path) { return asmplan::readCadAssembly(path); }

}  // namespace

PYBIND11_MODULE(_cad, m) {
  m.doc() = "asmplan's STEP and IGES reader (Open CASCADE), loaded for the first CAD file imported";
  using Reader = asmplan::CadAssembly (*)(const std::string&);
  m.def("reader", [] { return pybind11::capsule(reinterpret_cast<void*>(static_cast<Reader>(&readCad)), "asmplan.cad_reader"); });
}
