// libFuzzer target: product.json files (core/io/ProductLoader), meshes not
// read. Bad input must end in InputError, never in a crash, a hang or
// another exception.
#include "core/support/InputError.hpp"
#include "core/io/ProductLoader.hpp"
#include "tests/fuzz/FuzzInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace asmplan;
  const auto path = fuzz::writeScratch("product.json", fuzz::text(data, size));
  try {
    LoadOptions o;
    o.loadMeshes = false;
    (void)loadProduct(path.string(), o);
  } catch (const InputError&) {
  }
  return 0;
}
