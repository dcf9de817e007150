// The pictures' palette and sizes, in one place: the AND/OR diagram, the
// graph of assembly states, the bar charts and the viewer draw with them,
// so that they read as one family. Sizes are in points; the highlight
// colours of plans are render::highlightColours (render/diagram/Diagram.hpp).
#pragma once

#include <array>

#include "render/picture/Picture.hpp"

namespace asmplan::render::style {

inline constexpr Colour kInk{40, 40, 40};          // text and strokes
inline constexpr Colour kGrey{150, 150, 150};      // secondary strokes and text
inline constexpr Colour kNote{90, 90, 90};         // notes and subtitles
inline constexpr Colour kBorder{140, 140, 140};    // a card's outline
inline constexpr Colour kCardFill{252, 252, 252};  // a card's face
inline constexpr Colour kWhite{255, 255, 255};     // labels' backgrounds, text on a coloured box

inline constexpr double kMargin = 20;    // around a picture
inline constexpr double kLabel = 8.5;    // a card's text
inline constexpr double kLine = 10.5;    // the height of a line of it
inline constexpr double kArcLabel = 8;   // a hyperarc's or an edge's label

// The charts (bar chart, scatter plot): pixels a point, tick and axis text,
// grid lines.
inline constexpr double kChartScale = 1.5;
inline constexpr double kChartTick = 8.5;
inline constexpr double kChartText = 9;
inline constexpr Colour kChartGrid{226, 226, 226};

// The viewer. Its backgrounds and the released part are GL colours (RGB,
// 0 to 1); the panels' colours are 8-bit, as ImGui takes them.
inline constexpr std::array<float, 3> kFrameBackground{0.86f, 0.87f, 0.90f};  // behind the columns
inline constexpr std::array<float, 3> kViewBackground{0.93f, 0.94f, 0.96f};   // the 3D view's
inline constexpr std::array<float, 3> kReleased{1.0f, 0.55f, 0.1f};           // the part released, glowing
inline constexpr Colour kTrack{255, 255, 255, 220};  // the timeline's band
inline constexpr Colour kStepRunning{230, 120, 0};   // a step's bar while it runs
inline constexpr Colour kStepDone{120, 160, 210};    // ... once done
inline constexpr Colour kStepToCome{190, 195, 205};  // ... before it starts
inline constexpr Colour kLane{215, 215, 220};        // an arm's lane
// The workstation's actions: acquire, buffer, retrieve, mate (the order of
// ScheduleChart::Action::Kind).
inline constexpr std::array<Colour, 4> kActions{{{120, 150, 190}, {150, 90, 170}, {60, 150, 100}, {230, 120, 0}}};

}  // namespace asmplan::render::style
