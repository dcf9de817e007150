#include "core/counting/FamilySizes.hpp"

#include <stdexcept>
#include <string>

#include "core/graph/AndOrGraphBuilder.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/model/Synthetic.hpp"

namespace asmplan {

BigInt bellNumber(int n) {
  if (n < 0) throw std::invalid_argument("bellNumber of a negative number");
  // Each row of Bell's triangle starts with the last entry of the row above;
  // every next entry adds the one above it. Row k starts with B(k).
  std::vector<BigInt> row{BigInt(1)};
  for (int k = 0; k < n; ++k) {
    std::vector<BigInt> next{row.back()};
    for (const BigInt& above : row) next.push_back(next.back() + above);
    row = std::move(next);
  }
  return row.front();
}

namespace {

// Nodes and states of the family's AND/OR graph, as built.
std::pair<BigInt, BigInt> builtSizes(const std::string& spec) {
  ProductAnalysis analysis(syntheticProduct(spec));
  const BuildResult built = analysis.buildGraph();
  if (built.status != BuildStatus::Complete) throw std::runtime_error(spec + ": " + built.message);
  return {BigInt(built.graph.nodeCount()), countStates(built.graph)};
}

}  // namespace

std::vector<FamilySizeRow> familySizeTable(int maxParts) {
  if (maxParts < 1 || maxParts > 20) throw std::invalid_argument("familySizeTable: 1 to 20 parts");
  std::vector<FamilySizeRow> rows;
  for (int n = 1; n <= maxParts; ++n) {
    FamilySizeRow r;
    r.parts = n;
    std::tie(r.strongNodes, r.strongStates) = builtSizes("complete:" + std::to_string(n));
    std::tie(r.weakNodes, r.weakStates) = builtSizes("chain:" + std::to_string(n));
    r.strongStatesClosed = bellNumber(n);
    r.strongNodesClosed = (BigInt(1) << n) - 1;
    r.weakStatesClosed = BigInt(1) << (n - 1);
    r.weakNodesClosed = BigInt(n) * (n + 1) / 2;
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace asmplan
