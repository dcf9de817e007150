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
#include "core/scheduling/RepresentationComparison.hpp"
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

struct Figure {
  std::optional<int> actions;
  std::vector<WorkstationAction> trace;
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
            if (p.partCount() > 64)
              throw InputError(p.sourceFile, "", "schedule handles products of up to 64 parts; this one has " +
                                                     std::to_string(p.partCount()));
            const std::string ordersText =
                opts->orders.empty() ? (p.partCount() <= 8 ? "all" : "sample:1000:1") : opts->orders;
            auto orders = arrivalOrders(p, ordersText, "--orders");
            const JoinIndex joins(g);

            FixedSequence seq;
            PrecedenceDiagram diagram;
            if (opts->fixed.empty() || opts->precedence.empty()) {
              const PlanResult best = bestAssemblyPlans(g, p, {});
              if (best.status != PlanStatus::Solved) {
                std::cerr << "asmplan: no assembly plan for " << p.name << ": " << best.reason << "\n";
                return kNoPlan;
              }
              seq = sequenceOfPlan(best.plans[0]);
              diagram = diagramOfTree(g, p, best.plans[0]);
            }
            if (!opts->fixed.empty()) seq = parseFixedSequence(p, joins, opts->fixed, "--fixed");
            if (!opts->precedence.empty()) diagram = parsePrecedenceDiagram(p, opts->precedence, "--precedence");

            const std::size_t maxStates = opts->maxStates;
            std::optional<RepresentationComparison> reps;
            try {
              reps.emplace(g, p, joins, seq, diagram, opts->arms, maxStates);
            } catch (const WorkstationLimit& e) {
              throw InputError(p.sourceFile, "", std::string(e.what()) + " (raise --max-states, or use fewer parts)");
            }

            // exact[o][r], online[o][r]
            std::vector<std::vector<Figure>> exact(orders.size(), std::vector<Figure>(3)),
                online(orders.size(), std::vector<Figure>(3));
            // With --time-limit: the orders done when it runs out are the result.
            std::size_t done = 0;
            for (std::size_t o = 0; o < orders.size() && !s.deadline.expired(); ++o, ++done)
              for (int r = 0; r < RepresentationComparison::kCount; ++r) {
                try {
                  auto* trace = opts->actions ? &exact[o][static_cast<std::size_t>(r)].trace : nullptr;
                  exact[o][static_cast<std::size_t>(r)].actions = reps->leastActions(r, orders[o], trace);
                  if (opts->online) {
                    auto* otrace = opts->actions ? &online[o][static_cast<std::size_t>(r)].trace : nullptr;
                    online[o][static_cast<std::size_t>(r)].actions = reps->onlineActions(r, orders[o], otrace);
                  }
                } catch (const WorkstationLimit& e) {
                  std::string order;
                  for (int i : orders[o]) order += (order.empty() ? "" : ",") + p.parts[i].name;
                  throw InputError("--max-states", std::to_string(maxStates),
                                   std::string(e.what()) + " (" + RepresentationComparison::key(r) + ", order " +
                                       order + "); raise --max-states or use fewer parts");
                }
              }

            const std::size_t requested = orders.size();
            std::string partial;
            if (done < requested) {
              if (done == 0)
                throw InputError("--time-limit", "",
                                 "the time limit ran out before the first arrival order was scheduled");
              std::ostringstream m;
              m << "the time limit of " << s.deadline.seconds() << " s ran out after " << done << " of " << requested
                << " arrival orders: the figures are for those";
              partial = m.str();
              orders.resize(done);
              exact.resize(done);
              online.resize(done);
            }
            const char* names[3] = {RepresentationComparison::key(0), RepresentationComparison::key(1),
                                    RepresentationComparison::key(2)};
            auto average = [&](const std::vector<std::vector<Figure>>& f, std::size_t r) -> std::optional<double> {
              long long sum = 0, count = 0;
              for (const auto& row : f)
                if (row[r].actions) sum += *row[r].actions, ++count;
              if (count == 0) return std::nullopt;
              return static_cast<double>(sum) / static_cast<double>(count);
            };
            if (!opts->chart.empty()) {
              std::array<std::optional<double>, 3> averages;
              for (std::size_t r = 0; r < 3; ++r) averages[r] = average(exact, r);
              writeChart(p.name, orders.size(), opts->arms, averages, opts->chart);
            }
            auto orderNames = [&](const ArrivalOrder& o) {
              std::vector<std::string> v;
              for (int i : o) v.push_back(p.parts[i].name);
              return v;
            };
            if (opts->json) {
              using J = nlohmann::ordered_json;
              auto value = [](const std::optional<int>& v) { return v ? J(*v) : J(nullptr); };
              auto avgJson = [&](const std::vector<std::vector<Figure>>& f) {
                J a;
                for (std::size_t r = 0; r < 3; ++r) {
                  const auto v = average(f, r);
                  a[names[r]] = v ? J(*v) : J(nullptr);
                }
                return a;
              };
              J j;
              if (!partial.empty()) j["partial"] = {{"orders_done", done}, {"orders_requested", requested}, {"reason", partial}};
              j["arms"] = opts->arms;
              j["product"] = p.name;
              j["fixed_sequence"] = fixedSequenceText(g, seq);
              j["precedence_diagram"] = precedenceDiagramText(p, diagram);
              j["orders_kind"] = ordersText.rfind("sample:", 0) == 0 || ordersText == "all" ? ordersText : "listed";
              J list = J::array();
              for (std::size_t o = 0; o < orders.size(); ++o) {
                J e;
                e["order"] = orderNames(orders[o]);
                for (std::size_t r = 0; r < 3; ++r) e[names[r]] = value(exact[o][r].actions);
                if (opts->online) {
                  J on;
                  for (std::size_t r = 0; r < 3; ++r) on[names[r]] = value(online[o][r].actions);
                  e["online"] = on;
                }
                J reasons = J::object();
                for (int r = 0; r < RepresentationComparison::kCount; ++r)
                  if (!reps->obstacle(r).empty()) reasons[names[r]] = reps->obstacle(r);
                if (!reasons.empty()) e["reasons"] = reasons;
                if (opts->actions) {
                  J acts;
                  for (std::size_t r = 0; r < 3; ++r) {
                    J a = J::array();
                    for (const auto& x : exact[o][r].trace) a.push_back(actionText(g, x));
                    acts[names[r]] = a;
                  }
                  e["actions"] = acts;
                }
                list.push_back(e);
              }
              j["orders"] = list;
              j["average"] = avgJson(exact);
              if (opts->online) j["average"]["online"] = avgJson(online);
              std::cout << j.dump(2) << "\n";
              return kOk;
            }

            std::cout << p.name << ": " << opts->arms << " manipulators and a buffer, " << orders.size()
                      << " arrival order" << (orders.size() == 1 ? "" : "s") << " ("
                      << (ordersText == "all" || ordersText.rfind("sample:", 0) == 0 ? ordersText : "listed")
                      << "); least actions (acquire, buffer, retrieve, mate: one each)\n";
            if (!partial.empty()) std::cout << "  partial result: " << partial << "\n";
            std::cout << "  fixed sequence:     " << fixedSequenceText(g, seq) << "\n";
            std::cout << "  precedence diagram: " << precedenceDiagramText(p, diagram) << "\n";
            for (int r = 0; r < RepresentationComparison::kCount; ++r)
              if (!reps->obstacle(r).empty()) std::cout << "  " << names[r] << ": cannot complete: " << reps->obstacle(r) << "\n";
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
              for (std::size_t r = 0; r < 3; ++r) std::cout << std::setw(w) << value(false, r);
              if (opts->online) {
                std::cout << std::setw(w + 2) << value(true, 0) << std::setw(w + 5) << value(true, 1) << std::setw(w + 2)
                          << value(true, 2);
              }
              std::cout << "\n";
            };
            row("average", [&](bool on, std::size_t r) { return avgCell(average(on ? online : exact, r)); });
            const bool listRows = orders.size() <= 50 || opts->actions;
            if (listRows)
              for (std::size_t o = 0; o < orders.size(); ++o) {
                std::string label;
                for (int i : orders[o]) label += (label.empty() ? "" : ",") + p.parts[i].name;
                if (label.size() > 29) label = label.substr(0, 26) + "...";
                row(label, [&](bool on, std::size_t r) { return cell((on ? online : exact)[o][r].actions); });
                if (opts->actions)
                  for (std::size_t r = 0; r < 3; ++r) {
                    auto show = [&](const char* what, const Figure& f) {
                      if (!f.actions) return;
                      std::cout << "    " << what << ":";
                      for (const auto& x : f.trace) std::cout << " " << actionText(g, x) << ";";
                      std::cout << "\n";
                    };
                    show(names[r], exact[o][r]);
                    if (opts->online) show((std::string("online ") + names[r]).c_str(), online[o][r]);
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
