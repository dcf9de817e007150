// Bad input raises asmplan.InputError, a ValueError whose text is the
// command line's message (without "asmplan: "), with its file, place and
// reason as attributes; a graph too large for its limits raises
// asmplan.LimitError, a RuntimeError.
#include "app/python/Bindings.hpp"
#include "app/python/LimitError.hpp"
#include "core/support/InputError.hpp"

namespace py = pybind11;

namespace asmplan::python {

void bindErrors(py::module_& m) {
  static py::exception<InputError> inputError(m, "InputError", PyExc_ValueError);
  static py::exception<LimitError> limitError(m, "LimitError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const InputError& e) {
      py::object error = py::reinterpret_borrow<py::object>(inputError.ptr())(e.what());
      error.attr("file") = e.file();
      error.attr("place") = e.place();
      error.attr("reason") = e.reason();
      PyErr_SetObject(inputError.ptr(), error.ptr());
    } catch (const LimitError& e) {
      limitError(e.what());
    }
  });
}

}  // namespace asmplan::python
