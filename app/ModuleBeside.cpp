#include "app/ModuleBeside.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace asmplan::app {

void* moduleEntry(const char* module, const char* entry, const char* purpose) {
  Dl_info self{};
  if (!dladdr(reinterpret_cast<void*>(&moduleEntry), &self) || !self.dli_fname)
    throw std::runtime_error("cannot find the folder of asmplan's modules to load " + std::string(module));
  const std::string file = (std::filesystem::path(self.dli_fname).parent_path() / module).string();
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error("cannot load " + file + " " + purpose + ": " + dlerror());
  void* found = dlsym(handle, entry);
  if (!found) throw std::runtime_error(file + " has no " + entry);
  return found;
}

}  // namespace asmplan::app
