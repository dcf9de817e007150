#include "core/support/Remedy.hpp"

#include <gtest/gtest.h>

#include "core/io/ProductLoader.hpp"
#include "core/support/InputError.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

std::string wording(Remedy remedy, const std::string& subject) {
  return remedy == Remedy::ImportMeshes ? "import(\"" + subject + "\")" : "the remedy";
}

// Sets a wording for the test's time, and none again after it.
struct WithWording {
  explicit WithWording(RemedyWording w) { setRemedyWording(w); }
  ~WithWording() { setRemedyWording(nullptr); }
};

std::string loadError(const std::filesystem::path& path) {
  try {
    loadProduct(path.string());
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " loaded";
  return "";
}

TEST(Remedy, WithoutWordingTheClauseIsLeftOut) {
  setRemedyWording(nullptr);
  EXPECT_EQ(remedyMeans(Remedy::ListParts), "");
  EXPECT_EQ(remedyClause(Remedy::ListBlocking, " (", " lists them)"), "");
}

TEST(Remedy, TheProgramsWordingIsPutInTheSentence) {
  const WithWording w(wording);
  EXPECT_EQ(remedyClause(Remedy::ListBlocking, " (", " lists them)"), " (the remedy lists them)");
  EXPECT_EQ(remedyMeans(Remedy::ImportMeshes, "cap.obj"), "import(\"cap.obj\")");
}

TEST(Remedy, CoreMessagesNameNoCommandOfTheirOwn) {
  const auto dir = test::tempDir();
  test::writeFile(dir / "cap.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string file = (dir / "cap.obj").string();
  EXPECT_EQ(loadError(dir / "cap.obj"), file + ": is a mesh file, not a product");
  EXPECT_EQ(loadError(dir), dir.string() + ": the folder has no product.json: it holds meshes");
  const WithWording w(wording);
  EXPECT_EQ(loadError(dir / "cap.obj"), file + ": is a mesh file, not a product: import(\"" + file + "\") makes a product of it");
  EXPECT_EQ(loadError(dir), dir.string() + ": the folder has no product.json: it holds meshes, of which import(\"" +
                                dir.string() + "\") makes a product");
}

}  // namespace
}  // namespace asmplan
