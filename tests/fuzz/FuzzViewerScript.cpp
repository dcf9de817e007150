// libFuzzer target: viewer scripts (app/ViewerScript, which only needs core).
#include "app/ViewerScript.hpp"
#include "core/support/InputError.hpp"
#include "tests/fuzz/FuzzInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)asmplan::app::parseViewerScript(asmplan::fuzz::text(data, size), "fuzz.view");
  } catch (const asmplan::InputError&) {
  }
  return 0;
}
