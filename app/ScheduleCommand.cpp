// asmplan schedule PRODUCT [--arms M] [--fixed SEQ] [--precedence DIAGRAM]
//                  [--orders all|sample:K:SEED|ORDERS] [--online] [--actions] [--json]
#include <array>
#include <cctype>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/AverageText.hpp"
#include "app/Command.hpp"
#include "app/ExitCodes.hpp"
#include "app/NumberCheck.hpp"
#include "app/GraphSession.hpp"
#include "core/support/AtomicFile.hpp"
#include "core/scheduling/ArrivalOrders.hpp"
#include "core/scheduling/FixedSequence.hpp"
#include "core/support/InputError.hpp"
#include "core/search/PlanSearch.hpp"
#include "core/scheduling/PrecedenceDiagram.hpp"
#include "core/io/ScheduleJson.hpp"
#include "core/scheduling/RepresentationComparison.hpp"
#include "core/scheduling/ScheduleRun.hpp"
#include "core/scheduling/Workstation.hpp"

namespace asmplan::app {

namespace {

struct ScheduleOptions {
  GraphSession session;
  int arms = 2;
  std::string fixed, precedence, orders;
  std::string chart;
  bool online = false, actions = false, json = false;
  std::size_t maxStates = 5000000;
};

}  // namespace

Command addScheduleCommand(CLI::App& app, const FullModuleServices& full) {
  auto opts = std::make_shared<ScheduleOptions>();
  CLI::App* sub = app.add_subcommand(
      "schedule", "least workstation actions per arrival order: fixed sequence, precedence diagram, AND/OR graph");
  opts->session.addTo(sub);
  checkNumber(sub->add_option("--arms", opts->arms, "manipulators of the workstation")->capture_default_str(), 2, 8, true, "M");
  sub->add_option("--fixed", opts->fixed,
                  "the fixed sequence, its mates in order: \"a|b; a+b|c\" (default: one sequence of the best plan)");
  sub->add_option("--precedence", opts->precedence,
                  "the precedence diagram over liaisons: \"a-b < b-c; c-d < b-c\" (default: the best plan's order)");
  sub->add_option("--orders", opts->orders,
                  "arrival orders: all, sample:K:SEED, or orders \"a,b,c; c,b,a\" (default: all up to 8 parts, "
                  "else sample:1000:1)");
  sub->add_flag("--online", opts->online, "also report the online policy (no look-ahead; see docs/scheduling.md)");
  sub->add_flag("--actions", opts->actions, "list the actions of each schedule");
  checkNumber(sub->add_option("--max-states", opts->maxStates, "at most this many search states for one order")
                  ->capture_default_str(),
              1000, 2e8, true, "N");
  sub->add_flag("--json", opts->json, "print the result as JSON");
  sub->add_option("--chart", opts->chart, "also draw the averages as a bar chart into this PNG file");
  return {sub, [opts, writeChart = full.writeScheduleChart]() -> int {
            if (!opts->chart.empty()) {
              std::string ext = std::filesystem::path(opts->chart).extension().string();
              for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
              if (ext != ".png") throw InputError("--chart", opts->chart, "the chart is a PNG file: give FILE.png");
              checkOutputFile(opts->chart);
            }
            GraphSession& s = opts->session;
            if (int rc = s.build(); rc != kOk) return rc;
            const AndOrGraph& g = s.built.graph;
            const Product& p = s.analysis->product();
            ScheduleRequest q;
            q.arms = opts->arms;
            q.fixed = opts->fixed;
            q.precedence = opts->precedence;
            q.orders = opts->orders;
            q.online = opts->online;
            q.actions = opts->actions;
            q.maxStates = opts->maxStates;
            q.deadline = s.deadline;
            const ScheduleResult r = scheduleArrivalOrders(g, p, q);
            if (r.status == ScheduleResult::Status::NoPlan) {
              std::cerr << "asmplan: no assembly plan for " << p.name << ": " << r.noPlanReason << "\n";
              return kNoPlan;
            }
            const auto& orders = r.orders;
            const auto& exact = r.exact;
            const auto& online = r.online;
            const char* names[3] = {RepresentationComparison::key(0), RepresentationComparison::key(1),
                                    RepresentationComparison::key(2)};
            if (!opts->chart.empty()) {
              std::array<std::optional<double>, 3> averages;
              for (std::size_t k = 0; k < 3; ++k) averages[k] = r.average(k);
              writeChart(p.name, orders.size(), opts->arms, averages, opts->chart);
            }
            if (opts->json) {
              std::cout << scheduleJson(g, p, q, r).dump(2) << "\n";
              return kOk;
            }

            std::cout << p.name << ": " << opts->arms << " manipulators and a buffer, " << orders.size()
                      << " arrival order" << (orders.size() == 1 ? "" : "s") << " ("
                      << r.ordersKind()
                      << "); least actions (acquire, buffer, retrieve, mate: one each)\n";
            if (!r.partial.empty()) std::cout << "  partial result: " << r.partial << "\n";
            std::cout << "  fixed sequence:     " << fixedSequenceText(g, r.sequence) << "\n";
            std::cout << "  precedence diagram: " << precedenceDiagramText(p, r.diagram) << "\n";
            for (std::size_t k = 0; k < 3; ++k)
              if (!r.obstacles[k].empty()) std::cout << "  " << names[k] << ": cannot complete: " << r.obstacles[k] << "\n";
            auto cell = [](const std::optional<int>& v) { return v ? std::to_string(*v) : std::string("-"); };
            const auto avgCell = averageText;
            const int w = 12;
            std::cout << std::left << std::setw(30) << "" << std::right << std::setw(w) << "fixed" << std::setw(w)
                      << "precedence" << std::setw(w) << "andor";
            if (opts->online)
              std::cout << std::setw(w + 2) << "online fixed" << std::setw(w + 5) << "online preced." << std::setw(w + 2)
                        << "online andor";
            std::cout << "\n";
            auto row = [&](const std::string& label, auto&& value) {
              std::cout << std::left << std::setw(30) << label << std::right;
              for (std::size_t k = 0; k < 3; ++k) std::cout << std::setw(w) << value(false, k);
              if (opts->online) {
                std::cout << std::setw(w + 2) << value(true, 0) << std::setw(w + 5) << value(true, 1) << std::setw(w + 2)
                          << value(true, 2);
              }
              std::cout << "\n";
            };
            row("average", [&](bool on, std::size_t k) { return avgCell(r.average(k, on)); });
            const bool listRows = orders.size() <= 50 || opts->actions;
            if (listRows)
              for (std::size_t o = 0; o < orders.size(); ++o) {
                std::string label;
                for (int i : orders[o]) label += (label.empty() ? "" : ",") + p.parts[i].name;
                if (label.size() > 29) label = label.substr(0, 26) + "...";
                row(label, [&](bool on, std::size_t k) { return cell((on ? online : exact)[o][k].actions); });
                if (opts->actions)
                  for (std::size_t k = 0; k < 3; ++k) {
                    auto show = [&](const char* what, const ScheduleFigure& f) {
                      if (!f.actions) return;
                      std::cout << "    " << what << ":";
                      for (const auto& x : f.trace) std::cout << " " << actionText(g, x) << ";";
                      std::cout << "\n";
                    };
                    show(names[k], exact[o][k]);
                    if (opts->online) show((std::string("online ") + names[k]).c_str(), online[o][k]);
                  }
              }
            else
              std::cout << "(" << orders.size() << " orders: --json lists each one)\n";
            if (!opts->chart.empty()) std::cout << "wrote " << opts->chart << "\n";
            return kOk;
          },
          [opts, drawn = bool(full.writeScheduleChart)] { return !opts->chart.empty() && !drawn; }};
}

}  // namespace asmplan::app
