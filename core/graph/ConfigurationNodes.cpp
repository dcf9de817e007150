#include "core/graph/ConfigurationNodes.hpp"

#include "core/model/PartSetSyntax.hpp"
#include "core/support/InputError.hpp"

namespace asmplan {

std::vector<std::uint32_t> configurationNodes(const AndOrGraph& g, const Product& p, const std::string& text,
                                              const std::string& source, const std::string& place) {
  const auto blocks = parseConfiguration(p, text, source, place);
  std::vector<std::uint32_t> ids;
  std::string bad;
  for (const auto& b : blocks) {
    const long long id = g.findNode(b);
    if (id < 0) bad += (bad.empty() ? "" : ", ") + p.partSetName(b);
    else ids.push_back(static_cast<std::uint32_t>(id));
  }
  if (!bad.empty())
    throw InputError(source, place,
                     "not a node of the AND/OR graph (not connected, unstable, or never reached by feasible splits): " +
                         bad);
  return ids;
}

}  // namespace asmplan
