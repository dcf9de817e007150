// The exit codes of every asmplan command (design.md, "three error channels").
#pragma once

namespace asmplan::app {

inline constexpr int kOk = 0;
inline constexpr int kInternal = 1;  // a bug: an exception that is not about the input
inline constexpr int kBadInput = 2;  // a bad file, argument or environment
inline constexpr int kNoPlan = 3;    // the input is fine, but no plan exists

}  // namespace asmplan::app
