// Ctrl-C (SIGINT) and termination requests (SIGTERM), caught so that a
// long command can stop at a safe point: the animation export between two
// frames (its temporary output removed), the viewer's window between two
// frames. Exit with 128 + stopSignal() then, as shells expect.
#pragma once

namespace asmplan::app {

void catchStopSignals();
bool stopRequested();
int stopSignal();  // the signal that asked, 0 when none

}  // namespace asmplan::app
