// Product.graph(...) and the Graph it gives: its node and hyperarc arrays
// as NumPy arrays over the graph's own memory (read-only, kept alive by the
// Graph), node part sets as names, the exact counts as Python ints. The
// build releases the GIL; Ctrl-C stops it (KeyboardInterrupt), and an
// optional progress callback hears how far it got.
#include <optional>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "app/python/Bindings.hpp"
#include "app/python/Handles.hpp"
#include "app/python/LimitError.hpp"
#include "app/python/PythonValues.hpp"
#include "core/counting/Counts.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/search/NoPlanReason.hpp"
#include "core/support/MemoryBudget.hpp"
#include "core/support/WorkerThreads.hpp"

namespace py = pybind11;

namespace asmplan::python {

namespace {

using Progress = std::function<void(std::uint64_t, std::uint64_t, std::uint64_t)>;

// The build, the GIL released; Ctrl-C and the progress callback are heard
// each time the builder reports (every 1024 nodes expanded).
BuildResult build(const ProductAnalysis& analysis, BuildOptions options, const Progress& progress) {
  std::atomic<bool> stop{false};
  std::optional<py::error_already_set> raised;
  options.deadline = options.deadline.orWhen(&stop);
  options.progress = [&](std::uint64_t expanded, std::uint64_t found, std::uint64_t arcs) {
    if (stop) return;
    py::gil_scoped_acquire held;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (progress) progress(expanded, found, arcs);
    } catch (py::error_already_set& e) {
      raised.emplace(std::move(e));
      stop = true;
    }
  };
  BuildResult built;
  {
    py::gil_scoped_release released;
    built = analysis.buildGraph(options);
  }
  if (raised) throw std::move(*raised);
  return built;
}

// A NumPy view of one of the graph's arrays: no copy, read-only, the Graph
// object its base.
template <typename T>
py::array view(std::span<const T> data, const py::object& owner, std::vector<py::ssize_t> shape = {}) {
  if (shape.empty()) shape = {static_cast<py::ssize_t>(data.size())};
  py::array_t<T> a(shape, data.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

void checkNode(const AndOrGraph& g, std::size_t n) {
  if (n >= g.nodeCount()) throw py::index_error("node " + std::to_string(n) + " of " + std::to_string(g.nodeCount()));
}

void checkArc(const AndOrGraph& g, std::size_t h) {
  if (h >= g.hyperarcCount())
    throw py::index_error("hyperarc " + std::to_string(h) + " of " + std::to_string(g.hyperarcCount()));
}

}  // namespace

GraphClass bindGraph(py::module_& m, ProductClass& product) {
  product.def(
      "graph",
      [](ProductHandle& h, int maxArity, std::uint64_t maxNodes, std::uint64_t maxHyperarcs, double maxSplits,
         std::optional<double> maxMemory, std::optional<double> timeLimit, const Progress& progress) {
        const auto analysis = h.analysed();
        BuildOptions options;
        options.maxArity = maxArity;
        options.maxNodes = maxNodes;
        options.maxHyperarcs = maxHyperarcs;
        options.maxRootSplits = maxSplits;
        options.maxBytes = maxMemory ? *maxMemory : defaultMemoryBudget();
        if (timeLimit) options.deadline = Deadline::in(*timeLimit);
        BuildResult built = build(*analysis, options, progress);
        if (built.status == BuildStatus::LimitReached || built.status == BuildStatus::TimeLimit)
          throw LimitError(analysis->product().name + ": " + built.message);
        auto g = std::make_shared<GraphHandle>();
        g->analysis = analysis;
        g->assemblable = built.status == BuildStatus::Complete;
        if (!g->assemblable) g->reason = noPlanReason(analysis->product(), built);
        if (!g->assemblable && built.graph.nodeCount() == 0)  // the whole product alone, as `render` draws it
          built.graph = wholeProductGraph(analysis->product(), analysis->directions());
        g->graph = std::make_shared<const AndOrGraph>(std::move(built.graph));
        return g;
      },
      py::arg("max_arity") = 2, py::arg("max_nodes") = BuildOptions{}.maxNodes,
      py::arg("max_hyperarcs") = BuildOptions{}.maxHyperarcs, py::arg("max_splits") = BuildOptions{}.maxRootSplits,
      py::arg("max_memory") = py::none(), py::arg("time_limit") = py::none(), py::arg("progress") = py::none(),
      "The AND/OR graph of every assembly plan (the blocking relation first, once a product). Raises LimitError "
      "when a limit is met; progress(expanded, found, hyperarcs) is called now and then during a long build.");

  GraphClass graph(m, "Graph", "the AND/OR graph of a product's assembly plans");
  graph.def_property_readonly("product_name", [](const GraphHandle& h) { return h.graph->productName; })
      .def_property_readonly("part_names", [](const GraphHandle& h) { return h.graph->partNames; })
      .def_property_readonly("operation_names", [](const GraphHandle& h) { return h.graph->operationNames; })
      .def_property_readonly("direction_names", [](const GraphHandle& h) { return h.graph->directionNames; })
      .def_property_readonly("assemblable", [](const GraphHandle& h) { return h.assemblable; },
                             "False when the whole product cannot be taken apart (the graph is its one node)")
      .def_property_readonly("reason", [](const GraphHandle& h) { return h.reason; }, "why not, when not assemblable")
      .def_property_readonly("node_count", [](const GraphHandle& h) { return h.graph->nodeCount(); })
      .def_property_readonly("hyperarc_count", [](const GraphHandle& h) { return h.graph->hyperarcCount(); })
      .def("node_name", [](const GraphHandle& h, std::size_t n) { checkNode(*h.graph, n); return h.graph->nodeName(n); })
      .def_property_readonly("node_names",
                             [](const GraphHandle& h) {
                               std::vector<std::string> out;
                               for (std::size_t n = 0; n < h.graph->nodeCount(); ++n) out.push_back(h.graph->nodeName(n));
                               return out;
                             })
      .def("node_parts", [](const GraphHandle& h, std::size_t n) { checkNode(*h.graph, n); return partNames(h.product(), h.graph->nodeParts(n)); })
      .def(
          "find_node",
          [](const GraphHandle& h, const std::string& parts) -> std::optional<std::size_t> {
            const long long n = h.graph->findNode(parsePartSet(h.product(), parts, "find_node", "\"" + parts + "\""));
            if (n < 0) return std::nullopt;
            return static_cast<std::size_t>(n);
          },
          py::arg("parts"), "the node of the subassembly \"a+b+c\", or None")
      .def("arc_parent", [](const GraphHandle& h, std::size_t a) { checkArc(*h.graph, a); return h.graph->arcParent(a); })
      .def("arc_children",
           [](const GraphHandle& h, std::size_t a) {
             checkArc(*h.graph, a);
             const auto c = h.graph->arcChildren(a);
             return std::vector<std::uint32_t>(c.begin(), c.end());
           })
      .def("arc_operation",
           [](const GraphHandle& h, std::size_t a) {
             checkArc(*h.graph, a);
             return h.graph->operationNames[static_cast<std::size_t>(h.graph->arcOperation(a))];
           })
      .def_property_readonly(
          "node_masks",
          [](const py::object& self) {
            const auto& g = *self.cast<const GraphHandle&>().graph;
            return view(g.nodeMasks(), self, {static_cast<py::ssize_t>(g.nodeCount()), g.wordsPerSet()});
          },
          "uint64 (nodes, words): bit i of a node's words is part i")
      .def_property_readonly(
          "arc_begin", [](const py::object& self) { return view(self.cast<const GraphHandle&>().graph->arcBegins(), self); },
          "uint32 (nodes + 1): node n's hyperarcs are arc_begin[n] to arc_begin[n + 1]")
      .def_property_readonly(
          "children",
          [](const py::object& self) {
            const auto& g = *self.cast<const GraphHandle&>().graph;
            if (g.childBegins().empty()) return view(g.children(), self, {static_cast<py::ssize_t>(g.hyperarcCount()), 2});
            return view(g.children(), self);
          },
          "uint32: (hyperarcs, 2) for a binary graph, else flat, cut by child_begin")
      .def_property_readonly(
          "child_begin", [](const py::object& self) { return view(self.cast<const GraphHandle&>().graph->childBegins(), self); },
          "uint32 (hyperarcs + 1), empty for a binary graph")
      .def_property_readonly(
          "arc_weights", [](const py::object& self) { return view(self.cast<const GraphHandle&>().graph->arcWeights(), self); },
          "int32: each hyperarc's weight (the cost model's)")
      .def_property_readonly(
          "arc_directions",
          [](const py::object& self) { return view(self.cast<const GraphHandle&>().graph->arcDirections(), self); },
          "uint16: index into direction_names, 65535 for none")
      .def_property_readonly(
          "arc_operations",
          [](const py::object& self) { return view(self.cast<const GraphHandle&>().graph->arcOperations(), self); },
          "uint8: index into operation_names")
      .def_property_readonly(
          "arc_parents",
          [](const GraphHandle& h) {
            py::array_t<std::uint32_t> out(static_cast<py::ssize_t>(h.graph->hyperarcCount()));
            auto w = out.mutable_unchecked<1>();
            for (std::size_t n = 0; n < h.graph->nodeCount(); ++n)
              for (std::uint32_t a = h.graph->firstArc(n); a < h.graph->lastArc(n); ++a) w(a) = static_cast<std::uint32_t>(n);
            return out;
          },
          "uint32: each hyperarc's parent node (a copy)")
      .def(
          "counts",
          [](const GraphHandle& h, unsigned threads) {
            GraphCounts c;
            {
              py::gil_scoped_release released;
              c = countAll(*h.graph, threads ? threads : machineThreads());
            }
            py::dict out;
            out["nodes"] = c.nodes;
            out["hyperarcs"] = c.hyperarcs;
            out["trees"] = pythonInt(c.trees);
            out["sequences"] = pythonInt(c.sequences);
            out["states"] = pythonInt(c.states);
            return out;
          },
          py::arg("threads") = 0,
          "exact counts, as the command line's count: nodes, hyperarcs, trees (plans), sequences, states")
      .def("__repr__", [](const GraphHandle& h) {
        return "<asmplan.Graph " + h.graph->productName + ": " + std::to_string(h.graph->nodeCount()) + " nodes, " +
               std::to_string(h.graph->hyperarcCount()) + " hyperarcs>";
      });
  return graph;
}

}  // namespace asmplan::python
