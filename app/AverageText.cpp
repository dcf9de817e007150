#include "app/AverageText.hpp"

#include <iomanip>
#include <sstream>

namespace asmplan::app {

std::string averageText(const std::optional<double>& average) {
  if (!average) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(3) << *average;
  return os.str();
}

}  // namespace asmplan::app
