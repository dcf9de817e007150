#include "app/BuildMessage.hpp"

namespace asmplan::app {

std::string buildMessage(const BuildResult& built) {
  switch (built.limit) {
    case BuildLimit::Splits:
      return built.message + " (--max-splits)";
    case BuildLimit::Memory:
      return built.message + " (--max-memory)";
    case BuildLimit::Nodes:
      return built.nodesEstimated > 0 ? built.message + " (--max-nodes)" : built.message;
    case BuildLimit::Hyperarcs:
      return built.hyperarcsEstimated > 0 ? built.message + " (--max-hyperarcs)" : built.message;
    case BuildLimit::None:
      break;
  }
  return built.message;
}

}  // namespace asmplan::app
