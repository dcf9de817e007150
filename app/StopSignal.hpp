// Ctrl-C (SIGINT) and termination requests (SIGTERM). installStopHandling()
// (first thing in main, before any thread starts) sends them to one watcher
// thread. By default it removes the outputs being written under temporary
// names (core/support/TemporaryOutput) and exits with 128 + the signal, so that an
// interrupted command leaves neither a partial file nor a temporary. A long
// command that stops by itself at a safe point (the animation export between
// two frames, the viewer between two frames) calls catchStopSignals(): the
// signal is then only recorded, and a second one exits as by default.
#pragma once

namespace asmplan::app {

void installStopHandling();
void catchStopSignals();
bool stopRequested();
int stopSignal();  // the signal that asked, 0 when none

}  // namespace asmplan::app
