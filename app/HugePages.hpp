// Whether the asmplan loader (app/main.cpp) runs itself again with glibc's
// malloc on transparent huge pages, and with which GLIBC_TUNABLES.
//
// Why: on 4 KiB pages every fresh page costs a page fault, and this machine's
// faults are slow (a virtual machine's). assimp's OBJ reader allocates and
// fills a 16 MiB buffer for every file it reads, and a large graph's arrays
// run to hundreds of megabytes: `asmplan count` of the simple product took
// 5400 page faults, a third of its 105 ms. With glibc.malloc.hugetlb=1, malloc
// asks the kernel for 2 MiB pages (madvise) where it can: 1500 faults, 78 ms;
// chain:400 1.66 s -> 1.44 s, for 3% more memory. glibc reads its tunables
// from the environment at start only, hence the second start (about a
// millisecond). The loader speaks only the standard library.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace asmplan::app {

inline constexpr const char* kTransparentHugePages = "/sys/kernel/mm/transparent_hugepage/enabled";

// current: GLIBC_TUNABLES as the process got it (nullptr when unset);
// thpMode: the kernel's setting, as kTransparentHugePages reads
// ("always [madvise] never"). The tunables to run with, or nothing when
// there is no point: huge pages are already used for everything ("[always]")
// or not at all ("[never]", or no such file), or the user set the tunable
// themselves (glibc.malloc.hugetlb=0 turns this off).
inline std::optional<std::string> hugePageTunables(const char* current, std::string_view thpMode) {
  if (thpMode.find("[madvise]") == std::string_view::npos) return std::nullopt;
  const std::string now = current ? current : "";
  if (now.find("glibc.malloc.hugetlb") != std::string::npos) return std::nullopt;
  return now.empty() ? "glibc.malloc.hugetlb=1" : now + ":glibc.malloc.hugetlb=1";
}

}  // namespace asmplan::app
