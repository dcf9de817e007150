// The full module (app/CommandModules.hpp): every command, with the renderer
// and Open CASCADE.
#include "app/Command.hpp"
#include "app/BatchPlot.hpp"
#include "app/ScheduleChart.hpp"
#include "core/io/CadAssembly.hpp"
#include "render/gl/Image.hpp"

extern "C" __attribute__((visibility("default"))) int asmplan_main(int argc, char** argv) {
  using namespace asmplan;
  using namespace asmplan::app;
  FullModuleServices full;
  full.writeScheduleChart = [](const std::string& product, std::size_t orders, int arms,
                               const std::array<std::optional<double>, 3>& averages, const std::string& file) {
    render::writePng(scheduleChart(product, orders, arms, averages), file);
  };
  full.writeBatchPlot = [](const std::vector<nlohmann::ordered_json>& latest, const std::string& title,
                           const std::string& file) {
    const auto image = batchPlot(latest, title);
    if (image) render::writePng(*image, file);
    return image.has_value();
  };
  full.readCad = [](const std::string& file) { return readCadAssembly(file); };
  return runCommandLine(argc, argv, [&full](CLI::App& cli) {
    return std::vector<Command>{addGraphCommand(cli),        addPartsCommand(cli),        addCountCommand(cli),
                                addExplainCommand(cli),      addBlockingCommand(cli),     addClusterCommand(cli),
                                addImportCommand(cli, full), addPlanCommand(cli),         addScheduleCommand(cli, full),
                                addBatchCommand(cli, full),
                                addRenderCommand(cli),       addAnimateCommand(cli),      addViewCommand(cli),
                                addReproduceCommand(cli),    addCompletionCommand(cli),   addManualCommand(cli)};
  });
}
