#include "app/UnknownOption.hpp"

#include "core/support/ClosestName.hpp"

namespace asmplan::app {

std::string unexpectedArguments(const CLI::App& cli, const CLI::ExtrasError& e) {
  const CLI::App* sub = nullptr;
  for (const CLI::App* s : cli.get_subcommands()) sub = s;
  std::vector<std::string> words = sub ? sub->remaining() : std::vector<std::string>{};
  for (const auto& w : cli.remaining()) words.push_back(w);
  if (words.empty()) return std::string(e.what()) + " (see asmplan --help)";
  const std::string command = sub ? sub->get_name() : "asmplan";
  const std::string help = sub ? "asmplan " + command + " --help" : "asmplan --help";
  std::vector<std::string> options;
  for (const CLI::App* app : {sub, &cli}) {
    if (!app) continue;
    for (const CLI::Option* o : app->get_options()) {
      for (const auto& l : o->get_lnames()) options.push_back("--" + l);
      for (const auto& s : o->get_snames()) options.push_back("-" + s);
    }
  }
  std::string out;
  for (std::size_t k = 0; k < words.size(); ++k) {
    const std::string& w = words[k];
    if (!out.empty()) out += "; ";
    if (w.size() > 1 && w[0] == '-') {
      const std::string name = w.substr(0, w.find('='));
      const std::string near = closestName(name, options);
      out += command + " has no option " + name + (near.empty() ? "" : ": did you mean " + near + "?");
      // The word after an unknown option is most likely its value.
      if (w.find('=') == std::string::npos && k + 1 < words.size() && words[k + 1][0] != '-') ++k;
    } else {
      out += command + " takes one product: \"" + w + "\" is one word too many";
    }
  }
  return out + " (see " + help + ")";
}

}  // namespace asmplan::app
