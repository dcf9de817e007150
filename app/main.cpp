// asmplan: assembly planning with AND/OR graphs.
//
// The one command a user runs. It holds no command itself: it loads the
// module its command needs (app/CommandModules.hpp) and hands it the command
// line, so that a command which draws nothing starts without loading the
// renderer's two hundred shared libraries.
#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <system_error>

#include "app/CommandModules.hpp"
#include "app/ExitCodes.hpp"
#include "app/HugePages.hpp"

namespace {

namespace fs = std::filesystem;
using namespace asmplan::app;

// The folder of the modules, beside the folder of this binary.
fs::path moduleFolder(const char* argv0) {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) self = fs::absolute(argv0, ec);
  return (self.parent_path() / kModuleFolder).lexically_normal();
}

int runModule(const fs::path& folder, const char* name, int argc, char** argv) {
  const fs::path file = folder / name;
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    std::cerr << "asmplan: its module " << name << " is not in " << kModuleFolder
              << " beside the binary (copy or install the build's bin/ and lib/ folders together)\n";
    return kBadInput;
  }
  // The full module's libraries join the global scope: OSG finds GL
  // functions by name there (dlsym), and they must be libOSMesa's, which the
  // module lists first, not glvnd's libGL stubs.
  const bool full = std::string(name) == kFullModule;
  void* module = dlopen(file.c_str(), RTLD_NOW | (full ? RTLD_GLOBAL : RTLD_LOCAL));
  if (!module) {
    std::cerr << "asmplan: internal error: cannot load its module: " << dlerror() << "\n";
    return kInternal;
  }
  using Entry = int (*)(int, char**);
  const auto entry = reinterpret_cast<Entry>(dlsym(module, kModuleEntry));
  if (!entry) {
    std::cerr << "asmplan: internal error: cannot load its module: " << dlerror() << "\n";
    return kInternal;
  }
  return entry(argc, argv);  // the module stays loaded: its static objects live until exit
}

// A command (not --help or --version, which allocate little) runs itself
// again once with malloc on huge pages (app/HugePages.hpp). Not in a
// sanitizer build: its allocator is not glibc's, and each start costs a
// tenth of a second there. If exec fails, the command runs as it is.
void runOnHugePages(int argc, char** argv) {
#if !defined(ASMPLAN_SANITIZED)
  if (argc < 2 || argv[1][0] == '-') return;
  std::ifstream mode(kTransparentHugePages);
  const std::string setting{std::istreambuf_iterator<char>(mode), std::istreambuf_iterator<char>()};
  const char* current = std::getenv("GLIBC_TUNABLES");
  const auto tunables = hugePageTunables(current, setting);
  if (!tunables) return;
  const std::string before = current ? current : "";
  if (setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  if (current) setenv("GLIBC_TUNABLES", before.c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
#else
  (void)argc, (void)argv;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  runOnHugePages(argc, argv);
  const fs::path folder = moduleFolder(argv[0]);
  const bool drawing = argc > 1 && fullModuleCommand(argv[1]) != nullptr;
  const int code = runModule(folder, drawing ? kFullModule : kPlanningModule, argc, argv);
  if (code == kNeedsFullModule) return runModule(folder, kFullModule, argc, argv);
  return code;
}
