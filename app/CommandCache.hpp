// The command line's cache of blocking relations (core/feasibility/BlockingCache.hpp):
// its folder is ASMPLAN_CACHE when set and not empty ("off": no cache), else
// $XDG_CACHE_HOME/asmplan, else ~/.cache/asmplan (none without a home).
// The relations are marked with the GNU build ID of the module running, so a
// rebuilt or upgraded asmplan computes its own. Read here, in app only.
#pragma once

namespace asmplan {
class BlockingCache;
}

namespace asmplan::app {

// Null when there is no cache.
const BlockingCache* commandCache();

}  // namespace asmplan::app
