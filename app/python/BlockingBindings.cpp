// The geometry behind the graph, as the command line gives it in JSON:
// Product.blocking() (asmplan blocking --json: which parts block which along
// each candidate direction) and Product.explain(first, second) (asmplan
// explain --json: why a split is feasible or not), as Python dicts and lists.
#include "app/python/Bindings.hpp"
#include "app/python/Handles.hpp"
#include "core/feasibility/Interlock.hpp"
#include "core/graph/SplitExplanation.hpp"
#include "core/io/BlockingJson.hpp"
#include "core/io/ExplanationJson.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/support/InputError.hpp"

namespace py = pybind11;

namespace asmplan::python {

namespace {

// The JSON as Python objects, through Python's own json module: the same
// numbers, strings and order as the command line's text.
py::object pythonObject(const nlohmann::ordered_json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

}  // namespace

void bindBlocking(ProductClass& product) {
  product
      .def(
          "blocking",
          [](ProductHandle& h) {
            const auto analysis = h.analysed();
            const Product& p = analysis->product();
            if (!analysis->blocking())
              throw InputError(p.sourceFile, "", "this product has no geometry: nothing blocks anything");
            const DirectionSet& dirs = analysis->directions();
            const DirectionalBlocking& b = *analysis->blocking();
            return pythonObject(blockingJson(p, dirs, b, dirs.vectors, interlockedPairs(p, b)));
          },
          "the blocking relation over the planner's candidate directions, as `asmplan blocking --json` gives it: "
          "{'directions': [{'name': '+x', 'vector': [...], 'blocked_by': {part: [parts]}}, ...], 'overlaps': ..., "
          "'fits': ..., 'interlocks': ...}")
      .def(
          "explain",
          [](ProductHandle& h, const std::string& split) {
            const auto analysis = h.analysed();
            const auto [a, b] = parseSplit(analysis->product(), split, "explain", "\"" + split + "\"");
            return pythonObject(explanationJson(*analysis, explainSplit(*analysis, a, b)));
          },
          py::arg("split"),
          "why the split \"A|B\" (parts joined by +; A is the side that moves) is feasible or not, as `asmplan "
          "explain --split A|B --json` gives it: per direction, which part of A is blocked by which of B, and both "
          "sides' connection and stability");
}

}  // namespace asmplan::python
