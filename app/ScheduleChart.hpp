// The bar chart of a schedule comparison: the average least actions of the
// fixed sequence, the precedence diagram and the AND/OR graph. Drawn by
// `asmplan schedule --chart` and by the paper report (Table IV) alike.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "render/gl/Image.hpp"

namespace asmplan::app {

// averages: fixed, precedence, andor (nullopt: none completed).
render::Image scheduleChart(const std::string& product, std::size_t orders, int arms,
                            const std::array<std::optional<double>, 3>& averages);

}  // namespace asmplan::app
