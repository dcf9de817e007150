// A subcommand: its CLI11 parser and what to run once it has parsed.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json_fwd.hpp>

#include "app/CommandModules.hpp"

namespace asmplan {
struct CadAssembly;
}

namespace asmplan::app {

struct Command {
  Command(CLI::App* parser_, std::function<int()> run_, std::function<bool()> needsFullModule_ = {})
      : parser(parser_), run(std::move(run_)), needsFullModule(std::move(needsFullModule_)) {}
  CLI::App* parser = nullptr;
  std::function<int()> run;
  // Asked once the command line has parsed, before anything runs: true when
  // this run needs what only the full module links (app/CommandModules.hpp).
  std::function<bool()> needsFullModule;
};

// What the full module lends to commands that live in both modules; empty in
// the planning module.
struct FullModuleServices {
  // schedule --chart: the bar chart of the averages (fixed, precedence,
  // andor; nullopt: no order completed) into a PNG file.
  std::function<void(const std::string& product, std::size_t orders, int arms,
                     const std::array<std::optional<double>, 3>& averages, const std::string& file)>
      writeScheduleChart;
  // batch: the plot of its summary (time and graph size against parts) of
  // the latest records (core/batch/BatchResults) into a PNG file; false
  // when there is nothing to plot (no record with parts and a time).
  std::function<bool(const std::vector<nlohmann::ordered_json>& latest, const std::string& title,
                     const std::string& file)>
      writeBatchPlot;
  // import of a STEP or IGES file (Open CASCADE).
  std::function<CadAssembly(const std::string& file)> readCad;
};

Command addGraphCommand(CLI::App& app);
Command addPartsCommand(CLI::App& app);
Command addCountCommand(CLI::App& app);
Command addExplainCommand(CLI::App& app);
Command addBlockingCommand(CLI::App& app);
Command addClusterCommand(CLI::App& app);
Command addImportCommand(CLI::App& app, const FullModuleServices& full);
Command addPlanCommand(CLI::App& app);
Command addScheduleCommand(CLI::App& app, const FullModuleServices& full);
Command addBatchCommand(CLI::App& app, const FullModuleServices& full);
Command addRenderCommand(CLI::App& app);
Command addAnimateCommand(CLI::App& app);
Command addViewCommand(CLI::App& app);
Command addReproduceCommand(CLI::App& app);
Command addCompletionCommand(CLI::App& app);
Command addManualCommand(CLI::App& app);

// In the planning module, a full-module command: its name and description
// (for --help and "did you mean"); the rest of its command line is its own.
Command addFullModuleStub(CLI::App& app, const FullModuleCommand& command);

// The command line of either module: parse it, run the command, turn what
// went wrong into one message and an exit code (kNeedsFullModule when a
// command says so before it runs). commands(cli) adds every command, in the
// order --help lists them.
int runCommandLine(int argc, char** argv, const std::function<std::vector<Command>(CLI::App&)>& commands);

}  // namespace asmplan::app
