// libFuzzer target: the command-line syntaxes over a product (part sets,
// splits, configurations, precedence diagrams, fixed sequences), on the
// chain of six parts p1..p6. The first byte chooses the parser.
#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/scheduling/FixedSequence.hpp"
#include "core/support/InputError.hpp"
#include "core/graph/JoinIndex.hpp"
#include "core/model/PartSetSyntax.hpp"
#include "core/scheduling/PrecedenceDiagram.hpp"
#include "core/model/Synthetic.hpp"
#include "tests/fuzz/FuzzInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace asmplan;
  static const Product p = syntheticProduct("chain:6");
  static const AndOrGraph g = buildAndOrGraph(p, SplitFeasibility(p, DirectionSet{}, nullptr), DirectionSet{}).graph;
  static const JoinIndex joins(g);
  if (size == 0) return 0;
  const std::string s = fuzz::text(data + 1, size - 1);
  try {
    switch (data[0] % 5) {
      case 0: (void)parsePartSet(p, s, "fuzz", "set"); break;
      case 1: (void)parseSplit(p, s, "fuzz", "split"); break;
      case 2: (void)parseConfiguration(p, s, "fuzz", "configuration"); break;
      case 3: (void)parsePrecedenceDiagram(p, s, "fuzz"); break;
      default: (void)parseFixedSequence(p, joins, s, "fuzz"); break;
    }
  } catch (const InputError&) {
  }
  return 0;
}
