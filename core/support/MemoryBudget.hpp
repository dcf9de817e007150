// The memory a graph build may take by default: three quarters of this
// machine's (BuildOptions::maxBytes), for the command line and the Python
// module alike; 0 when the machine does not say.
#pragma once

namespace asmplan {

double defaultMemoryBudget();

}  // namespace asmplan
