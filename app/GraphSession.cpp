#include "app/GraphSession.hpp"

#include <iostream>

#include "app/ExitCodes.hpp"
#include "core/NoPlanReason.hpp"

namespace asmplan::app {

void GraphSession::addTo(CLI::App* sub) {
  product.addTo(sub);
  sub->add_option("--max-arity", maxArity, "largest number of children of a hyperarc (2: binary; up to 8)")
      ->check(CLI::Range(2, 8));
}

int GraphSession::build() {
  analysis = product.load();
  BuildOptions options;
  options.maxArity = maxArity;
  built = analysis->buildGraph(options);
  if (built.status != BuildStatus::Complete) {
    std::cerr << "asmplan: no assembly plan exists for " << analysis->product().name << ": "
              << noPlanReason(analysis->product(), built) << "\n";
    return built.status == BuildStatus::NotAssemblable ? kNoPlan : kBadInput;
  }
  return kOk;
}

int GraphSession::checkPlanExists(const GraphCounts& counts) const {
  if (!counts.trees.is_zero()) return kOk;
  std::cerr << "asmplan: no assembly plan exists for " << analysis->product().name << ": "
            << noPlanReason(analysis->product(), built) << "\n";
  return kNoPlan;
}

}  // namespace asmplan::app
