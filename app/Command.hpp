// A subcommand: its CLI11 parser and what to run once it has parsed.
#pragma once

#include <functional>
#include <memory>

#include <CLI/CLI.hpp>

namespace asmplan::app {

struct Command {
  CLI::App* parser = nullptr;
  std::function<int()> run;
};

Command addGraphCommand(CLI::App& app);
Command addPartsCommand(CLI::App& app);
Command addCountCommand(CLI::App& app);
Command addExplainCommand(CLI::App& app);
Command addBlockingCommand(CLI::App& app);
Command addClusterCommand(CLI::App& app);
Command addImportCommand(CLI::App& app);
Command addPlanCommand(CLI::App& app);
Command addScheduleCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addAnimateCommand(CLI::App& app);
Command addViewCommand(CLI::App& app);
Command addReproduceCommand(CLI::App& app);
Command addCompletionCommand(CLI::App& app);
Command addManualCommand(CLI::App& app);

}  // namespace asmplan::app
