// A program of someone who uses the installed asmplan library: it loads a
// product, builds its AND/OR graph and prints its counts and best cost.
// Built by find_package(asmplan) (CMakeLists.txt here) and by pkg-config
// (run.sh), against an installed prefix only.
#include <iostream>

#include <asmplan/core/counting/Counts.hpp>
#include <asmplan/core/graph/ProductAnalysis.hpp>
#include <asmplan/core/io/ProductLoader.hpp>
#include <asmplan/core/search/PlanSearch.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer PRODUCT\n";
    return 2;
  }
  const asmplan::ProductAnalysis analysis(asmplan::loadProduct(argv[1]));
  const asmplan::BuildResult built = analysis.buildGraph();
  const asmplan::GraphCounts counts = asmplan::countAll(built.graph);
  const asmplan::PlanResult best = asmplan::bestAssemblyPlans(built.graph, analysis.product(), {});
  std::cout << counts.nodes << " nodes, " << counts.hyperarcs << " hyperarcs, " << counts.trees << " trees, "
            << counts.sequences << " sequences, best cost " << best.cost << "\n";
  return best.status == asmplan::PlanStatus::Solved ? 0 : 3;
}
