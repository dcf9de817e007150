// The planning module (app/CommandModules.hpp): every command that draws
// nothing, without the renderer or Open CASCADE.
#include "app/Command.hpp"

extern "C" __attribute__((visibility("default"))) int asmplan_main(int argc, char** argv) {
  using namespace asmplan::app;
  return runCommandLine(argc, argv, [](CLI::App& cli) {
    const FullModuleServices none;
    std::vector<Command> commands{addGraphCommand(cli),        addPartsCommand(cli),   addCountCommand(cli),
                                  addExplainCommand(cli),      addBlockingCommand(cli), addClusterCommand(cli),
                                  addImportCommand(cli, none), addPlanCommand(cli),    addScheduleCommand(cli, none),
                                  addBatchCommand(cli, none)};
    for (const auto& c : kFullModuleCommands) commands.push_back(addFullModuleStub(cli, c));
    return commands;
  });
}
