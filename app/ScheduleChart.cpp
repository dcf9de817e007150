#include "app/ScheduleChart.hpp"

#include "app/AverageText.hpp"
#include "render/diagram/BarChart.hpp"

namespace asmplan::app {

render::Image scheduleChart(const std::string& product, std::size_t orders, int arms,
                            const std::array<std::optional<double>, 3>& averages) {
  render::BarChart chart;
  chart.title = product + ": average workstation actions over " + std::to_string(orders) + " arrival order" +
                (orders == 1 ? "" : "s");
  chart.subtitle = std::to_string(arms) + " manipulators and a buffer; the least actions of each order, averaged";
  chart.yLabel = "actions";
  const char* names[3] = {"fixed sequence", "precedence diagram", "AND/OR graph"};
  for (std::size_t r = 0; r < 3; ++r) {
    chart.categories.push_back(names[r]);
    chart.values.push_back(averages[r].value_or(0.0));
    chart.valueLabels.push_back(averages[r] ? averageText(averages[r]) : "none completed");
  }
  return render::renderBarChart(chart, 900, 520);
}

}  // namespace asmplan::app
