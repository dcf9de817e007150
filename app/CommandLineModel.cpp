#include "app/CommandLineModel.hpp"

namespace asmplan::app {

namespace {

// An IsMember check describes itself as "{3d,split}": its words.
std::vector<std::string> choicesOf(CLI::Option* o) {
  for (int i = 0;; ++i) {
    CLI::Validator* v = nullptr;
    try {
      v = o->get_validator(i);
    } catch (const CLI::OptionNotFound&) {
      return {};
    }
    const std::string d = v->get_description();
    if (d.size() < 3 || d.front() != '{' || d.back() != '}') continue;
    std::vector<std::string> words;
    std::size_t start = 1;
    while (start < d.size() - 1) {
      const std::size_t end = std::min(d.find(',', start), d.size() - 1);
      words.push_back(d.substr(start, end - start));
      start = end + 1;
    }
    return words;
  }
}

OptionModel optionModel(CLI::Option* o) {
  OptionModel m;
  for (const auto& s : o->get_snames()) m.names.push_back("-" + s);
  for (const auto& l : o->get_lnames()) m.names.push_back("--" + l);
  if (o->get_type_size() != 0) m.value = o->get_option_text().empty() ? o->get_type_name() : o->get_option_text();
  m.choices = choicesOf(o);
  m.help = o->get_description();
  m.group = o->get_group();
  return m;
}

}  // namespace

std::vector<CommandModel> commandLineModel(CLI::App& cli) {
  std::vector<CommandModel> out;
  for (CLI::App* sub : cli.get_subcommands(std::function<bool(CLI::App*)>([](CLI::App*) { return true; }))) {
    CommandModel c;
    c.name = sub->get_name();
    c.help = sub->get_description();
    for (CLI::Option* o : sub->get_options()) {
      if (o->get_positional()) {
        c.positional = o->get_name(true, false);
        c.positionalHelp = o->get_description();
        continue;
      }
      c.options.push_back(optionModel(o));
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace asmplan::app
