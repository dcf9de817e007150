// The pictures' palette and sizes, in one place: the AND/OR diagram, the
// graph of assembly states and the bar charts draw with them, so that they
// read as one family. Sizes are in points; the highlight colours of plans
// are render::highlightColours (render/diagram/Diagram.hpp).
#pragma once

#include "render/picture/Picture.hpp"

namespace asmplan::render::style {

inline constexpr Colour kInk{40, 40, 40};          // text and strokes
inline constexpr Colour kGrey{150, 150, 150};      // secondary strokes and text
inline constexpr Colour kNote{90, 90, 90};         // notes and subtitles
inline constexpr Colour kBorder{140, 140, 140};    // a card's outline
inline constexpr Colour kCardFill{252, 252, 252};  // a card's face
inline constexpr Colour kWhite{255, 255, 255};     // labels' backgrounds

inline constexpr double kMargin = 20;    // around a picture
inline constexpr double kLabel = 8.5;    // a card's text
inline constexpr double kLine = 10.5;    // the height of a line of it
inline constexpr double kArcLabel = 8;   // a hyperarc's or an edge's label

}  // namespace asmplan::render::style
