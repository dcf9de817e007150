// How many threads the parallel parts of core (the blocking relation, the
// advice on inseparable pairs) use when the caller does not say: one per
// processor of the machine. Callers pass their own count (the asmplan
// command reads ASMPLAN_THREADS, app/ThreadCount); results are the same for
// any count, and tests compare them.
#pragma once

namespace asmplan {

unsigned machineThreads();

}  // namespace asmplan
