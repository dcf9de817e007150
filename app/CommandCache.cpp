#include "app/CommandCache.hpp"

#include <link.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "core/feasibility/BlockingCache.hpp"

namespace asmplan::app {

namespace {

// The GNU build ID of the loaded object that holds this function, as its
// bytes (the cache digests it); "" when it has none.
std::string buildId() {
  struct Search {
    std::uintptr_t address;
    std::string id;
  } search{reinterpret_cast<std::uintptr_t>(&buildId), ""};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto& s = *static_cast<Search*>(data);
        bool holds = false;
        for (int k = 0; k < info->dlpi_phnum && !holds; ++k) {
          const auto& ph = info->dlpi_phdr[k];
          const std::uintptr_t start = info->dlpi_addr + ph.p_vaddr;
          holds = ph.p_type == PT_LOAD && s.address >= start && s.address < start + ph.p_memsz;
        }
        if (!holds) return 0;
        for (int k = 0; k < info->dlpi_phnum; ++k) {
          const auto& ph = info->dlpi_phdr[k];
          if (ph.p_type != PT_NOTE) continue;
          const auto* at = reinterpret_cast<const unsigned char*>(info->dlpi_addr + ph.p_vaddr);
          const auto* end = at + ph.p_memsz;
          while (at + sizeof(ElfW(Nhdr)) <= end) {
            ElfW(Nhdr) note;
            std::memcpy(&note, at, sizeof note);
            const auto* name = at + sizeof note;
            const auto* desc = name + ((note.n_namesz + 3) & ~3u);
            const auto* next = desc + ((note.n_descsz + 3) & ~3u);
            if (next > end) break;
            if (note.n_type == NT_GNU_BUILD_ID && note.n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
              s.id.assign(reinterpret_cast<const char*>(desc), note.n_descsz);
              return 1;
            }
            at = next;
          }
        }
        return 1;
      },
      &search);
  return search.id;
}

std::string folder() {
  if (const char* set = std::getenv("ASMPLAN_CACHE"); set && *set) return std::strcmp(set, "off") == 0 ? "" : set;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/') return std::string(xdg) + "/asmplan";
  if (const char* home = std::getenv("HOME"); home && *home == '/') return std::string(home) + "/.cache/asmplan";
  return "";
}

}  // namespace

const BlockingCache* commandCache() {
  static const std::unique_ptr<BlockingCache> cache = []() -> std::unique_ptr<BlockingCache> {
    const std::string where = folder(), id = buildId();
    if (where.empty() || id.empty()) return nullptr;
    return std::make_unique<BlockingCache>(where, id);
  }();
  return cache.get();
}

}  // namespace asmplan::app
