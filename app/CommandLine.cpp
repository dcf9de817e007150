// The command line shared by both modules (app/CommandModules.hpp).
#include <malloc.h>

#include <iostream>
#include <string>
#include <vector>

#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/RemedyWording.hpp"
#include "app/StopSignal.hpp"
#include "app/UnknownOption.hpp"
#include "core/support/ClosestName.hpp"
#include "core/support/InputError.hpp"
#include "app/ThreadCount.hpp"
#include "render/gl/RenderError.hpp"

namespace asmplan::app {

int runCommandLine(int argc, char** argv, const std::function<std::vector<Command>(CLI::App&)>& addCommands) {
  // assimp's OBJ reader allocates and fills a 16 MiB buffer for every mesh
  // file it reads (the files core/mesh/PlainObj leaves to it). Served from the heap and kept there once freed, the memory is
  // mapped once per run rather than once per mesh: a quarter of the time of
  // `count` on the example product goes otherwise to the page faults.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  setRemedyWording(commandLineRemedy);  // core's messages name the commands that help
  CLI::App cli{"asmplan: the AND/OR graph of a product's assembly plans and its exact counts and searches"};
  cli.name("asmplan");
  cli.require_subcommand(1);
  cli.set_version_flag("-V,--version", std::string("asmplan ") + ASMPLAN_VERSION, "print the version and exit");
  std::vector<Command> commands = addCommands(cli);
  // The first word names a command: say so when it does not, and list them.
  std::string known;
  std::vector<std::string> names;
  for (const auto& c : commands) {
    known += (known.empty() ? "" : ", ") + c.parser->get_name();
    names.push_back(c.parser->get_name());
  }
  if (argc == 1) {
    std::cerr << "asmplan: give a command: " << known << " (see asmplan --help)\n";
    return kBadInput;
  }
  if (argv[1][0] != '-') {
    bool found = false;
    for (const auto& c : commands) found = found || c.parser->get_name() == argv[1];
    if (!found) {
      const std::string near = closestName(argv[1], names);
      std::cerr << "asmplan: unknown command \"" << argv[1] << "\""
                << (near.empty() ? "" : ": did you mean \"" + near + "\"?") << " (the commands: " << known
                << "; see asmplan --help)\n";
      return kBadInput;
    }
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ExtrasError& e) {
    std::cerr << "asmplan: " << unexpectedArguments(cli, e) << "\n";
    return kBadInput;
  } catch (const CLI::ParseError& e) {
    std::string help = "asmplan --help";
    for (const CLI::App* sub : cli.get_subcommands()) help = "asmplan " + sub->get_name() + " --help";
    std::string what = e.what();
    // CLI11 says "--fps: 1 required FPS (1 to 120, default 30) missing".
    if (const std::size_t colon = what.find(": "); what.size() > 8 && what.ends_with(" missing") &&
                                                   colon != std::string::npos && what.find(" required ") != std::string::npos)
      what = what.substr(0, colon) + ": its value is missing (write it after the option)";
    std::cerr << "asmplan: " << what << " (see " << help << ")\n";
    return kBadInput;
  }
  if (const std::string why = threadCountProblem(); !why.empty()) {
    std::cerr << "asmplan: " << why << "\n";
    return kBadInput;
  }
  try {
    for (auto& c : commands) {
      if (!c.parser->parsed()) continue;
      if (c.needsFullModule && c.needsFullModule()) return kNeedsFullModule;
      installStopHandling();  // before any thread starts, after the last chance to hand over
      try {
        return c.run();
      } catch (const render::RenderError& e) {  // this machine cannot draw: said the same way by every command
        std::cerr << "asmplan: " << c.parser->get_name() << ": " << e.what() << "\n";
        return kBadInput;
      }
    }
    return kBadInput;
  } catch (const InputError& e) {
    std::cerr << "asmplan: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "asmplan: out of memory\n";
    return kInternal;
  } catch (const std::exception& e) {
    std::cerr << "asmplan: internal error: " << e.what() << "\n";
    return kInternal;
  }
}

Command addFullModuleStub(CLI::App& app, const FullModuleCommand& command) {
  CLI::App* sub = app.add_subcommand(std::string(command.name), std::string(command.description));
  sub->prefix_command();  // its options are the full module's to parse
  sub->set_help_flag();
  return {sub, []() -> int { return kNeedsFullModule; }, [] { return true; }};
}

}  // namespace asmplan::app
