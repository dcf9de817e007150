// The average least actions of a schedule comparison as printed by
// `asmplan schedule`, its chart and the paper report's Table IV.
#pragma once

#include <optional>
#include <string>

namespace asmplan::app {

// "9.833"; "-" when no order was completed.
std::string averageText(const std::optional<double>& average);

}  // namespace asmplan::app
