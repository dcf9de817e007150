// Functions called straight from CPython, not through pybind11's
// dispatcher (the calls a loop makes millions of times: Graph.best_plan):
// their arguments matched as Python matches them, and a C++ exception
// turned into the Python error pybind11 would have raised, by the same
// translators (app/python/ErrorBindings.cpp).
#pragma once

#include <array>
#include <cstddef>

#include <pybind11/pybind11.h>

namespace asmplan::python {

// Runs f, which returns a new reference (or nullptr with a Python error
// set); an exception it throws becomes the Python error, and nullptr.
template <typename F>
PyObject* translated(F&& f) noexcept {
  try {
    return f();
  } catch (pybind11::error_already_set& e) {
    e.restore();
  } catch (...) {
    if (!pybind11::detail::apply_exception_translators(pybind11::detail::get_local_internals().registered_exception_translators) &&
        !pybind11::detail::apply_exception_translators(pybind11::detail::get_internals().registered_exception_translators))
      PyErr_SetString(PyExc_SystemError, "asmplan: an exception no translator knows");
  }
  return nullptr;
}

// A vectorcall's arguments (args[0, nargs) positional, then one a name of
// kwnames) put in the order of the parameters `names`, every one optional:
// nullptr where not given. False, with Python's TypeError, for too many, an
// unknown name or one given twice.
template <std::size_t N>
bool matchArguments(const char* function, const std::array<const char*, N>& names, PyObject* const* args,
                    Py_ssize_t nargs, PyObject* kwnames, std::array<PyObject*, N>& out) {
  out.fill(nullptr);
  if (nargs > static_cast<Py_ssize_t>(N)) {
    PyErr_Format(PyExc_TypeError, "%s() takes at most %zu arguments (%zd given)", function, N, nargs);
    return false;
  }
  for (Py_ssize_t i = 0; i < nargs; ++i) out[static_cast<std::size_t>(i)] = args[i];
  const Py_ssize_t keywords = kwnames ? PyTuple_GET_SIZE(kwnames) : 0;
  for (Py_ssize_t i = 0; i < keywords; ++i) {
    PyObject* name = PyTuple_GET_ITEM(kwnames, i);
    std::size_t k = 0;
    while (k < N && PyUnicode_CompareWithASCIIString(name, names[k]) != 0) ++k;
    if (k == N) {
      PyErr_Format(PyExc_TypeError, "%s() got an unexpected keyword argument '%U'", function, name);
      return false;
    }
    if (out[k]) {
      PyErr_Format(PyExc_TypeError, "%s() got multiple values for argument '%s'", function, names[k]);
      return false;
    }
    out[k] = args[nargs + i];
  }
  return true;
}

// An argument that is a flag: its truth, as `if` sees it (-1: an error).
inline int flagArgument(PyObject* value, bool absent) { return value ? PyObject_IsTrue(value) : absent; }

// An argument that is a count: an int of 0 or more (-1: an error set).
inline Py_ssize_t countArgument(const char* function, const char* name, PyObject* value, Py_ssize_t absent) {
  if (!value) return absent;
  const Py_ssize_t n = PyNumber_AsSsize_t(value, PyExc_OverflowError);
  if (n == -1 && PyErr_Occurred()) return -1;
  if (n < 0) {
    PyErr_Format(PyExc_ValueError, "%s(): %s must be 0 or more, not %zd", function, name, n);
    return -1;
  }
  return n;
}

}  // namespace asmplan::python
