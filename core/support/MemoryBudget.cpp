#include "core/support/MemoryBudget.hpp"

#include <unistd.h>

namespace asmplan {

double defaultMemoryBudget() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || size <= 0) return 0;
  return 0.75 * static_cast<double>(pages) * static_cast<double>(size);
}

}  // namespace asmplan
