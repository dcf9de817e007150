// Graph.state_graph(): the graph of assembly states (configurations, and
// the joins between them) of a small product, built explicitly; and
// Graph.to_json(), the command line's `graph --json`, with it or without.
#include <sstream>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "app/python/Bindings.hpp"
#include "app/python/Handles.hpp"
#include "app/python/PythonValues.hpp"
#include "core/counting/Counts.hpp"
#include "core/counting/StateGraph.hpp"
#include "core/io/GraphJson.hpp"
#include "core/support/InputError.hpp"
#include "core/support/WorkerThreads.hpp"

namespace py = pybind11;

namespace asmplan::python {

namespace {

struct StateGraphHandle {
  StateGraph states;
};

// The state graph, refused up front (as `graph --states`) when its
// configurations, counted without building it, are more than maxStates.
StateGraph build(const AndOrGraph& g, std::size_t maxStates) {
  py::gil_scoped_release released;
  const BigInt configurations = countStates(g);
  if (configurations > maxStates)
    throw InputError("", "max_states",
                     "the graph of assembly states has " + configurations.str() + " configurations, more than " +
                         std::to_string(maxStates));
  return *buildStateGraph(g, maxStates);
}

}  // namespace

void bindStateGraph(py::module_& m, GraphClass& graph) {
  py::class_<StateGraphHandle, std::shared_ptr<StateGraphHandle>>(
      m, "StateGraph", "the graph of assembly states: configurations (blocks that are AND/OR nodes) and joins")
      .def_property_readonly("configurations", [](const StateGraphHandle& s) { return s.states.configurations; },
                             "each configuration's blocks as node ids, most blocks first (0: every part alone)")
      .def_property_readonly(
          "edges",
          [](const StateGraphHandle& s) {
            py::array_t<std::uint32_t> out({static_cast<py::ssize_t>(s.states.edges.size()), py::ssize_t{3}});
            auto w = out.mutable_unchecked<2>();
            for (std::size_t e = 0; e < s.states.edges.size(); ++e) {
              w(e, 0) = s.states.edges[e].from;
              w(e, 1) = s.states.edges[e].to;
              w(e, 2) = s.states.edges[e].hyperarc;
            }
            return out;
          },
          "uint32 (edges, 3): from, to (configurations) and the hyperarc that joins")
      .def_property_readonly("initial", [](const StateGraphHandle& s) { return s.states.initial(); })
      .def_property_readonly("final", [](const StateGraphHandle& s) { return s.states.final(); })
      .def(
          "count_paths",
          [](const StateGraphHandle& s) {
            return pythonInt(s.states.countPaths());
          },
          "the paths from the initial to the final configuration: the assembly sequences")
      .def("__len__", [](const StateGraphHandle& s) { return s.states.configurations.size(); })
      .def("__repr__", [](const StateGraphHandle& s) {
        return "<asmplan.StateGraph " + std::to_string(s.states.configurations.size()) + " configurations, " +
               std::to_string(s.states.edges.size()) + " edges>";
      });

  graph
      .def(
          "state_graph",
          [](const GraphHandle& h, std::size_t maxStates) {
            auto s = std::make_shared<StateGraphHandle>();
            s->states = build(*h.graph, maxStates);
            return s;
          },
          py::arg("max_states") = 100000,
          "the graph of assembly states, built (refused with InputError beyond max_states configurations; "
          "counts()['states'] gives its size without building it)")
      .def(
          "to_json",
          [](const GraphHandle& h, bool states, std::size_t maxStates, unsigned threads) {
            std::optional<StateGraph> sg;
            if (states) sg = build(*h.graph, maxStates);
            std::ostringstream out;
            {
              py::gil_scoped_release released;
              const GraphCounts counts = countAll(*h.graph, threads ? threads : machineThreads());
              writeGraphJson(out, *h.graph, counts, h.product(), sg ? &*sg : nullptr);
            }
            return out.str();
          },
          py::arg("states") = false, py::arg("max_states") = 100000, py::arg("threads") = 0,
          "the graph as the command line's `graph --json` prints it (with states=True: `graph --json --states`)");
}

}  // namespace asmplan::python
