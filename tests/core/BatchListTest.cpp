// What asmplan batch runs over (core/batch/BatchList): product folders and
// meshes, found in list files, folders of them, or given one by one.
#include <gtest/gtest.h>

#include "core/batch/BatchList.hpp"
#include "core/support/InputError.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

namespace fs = std::filesystem;
using test::tempDir;
using test::writeFile;
using Kind = BatchEntry::Kind;

// A folder of four sources: a product folder, a folder with a manifest, a
// folder of meshes, a folder with a meshes/ folder; and one that is none.
fs::path dataset() {
  const fs::path d = tempDir() / "data";
  writeFile(d / "a_product" / "product.json", "{}");
  writeFile(d / "b_manifest" / "manifest.json", "{}");
  writeFile(d / "c_meshes" / "x.stl", "solid x\nendsolid x\n");
  writeFile(d / "d_nested" / "meshes" / "y.obj", "v 0 0 0\n");
  writeFile(d / "e_notes" / "README.md", "not a product\n");
  writeFile(d / "list.txt", "");
  return d;
}

TEST(BatchList, EachKindOfSourceIsOneProductNamedAfterItsFolder) {
  const fs::path d = dataset();
  const auto p = batchEntry(d / "a_product");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->name, "a_product");
  EXPECT_EQ(p->kind, Kind::Product);
  EXPECT_EQ(p->source, d / "a_product");
  const auto m = batchEntry(d / "b_manifest");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->kind, Kind::Meshes);
  EXPECT_EQ(m->source, d / "b_manifest" / "manifest.json");
  const auto c = batchEntry(d / "c_meshes/");  // a trailing separator names the same folder
  ASSERT_TRUE(c);
  EXPECT_EQ(c->name, "c_meshes");
  EXPECT_EQ(c->source, d / "c_meshes");
  const auto n = batchEntry(d / "d_nested");
  ASSERT_TRUE(n);
  EXPECT_EQ(n->name, "d_nested");
  EXPECT_EQ(n->source, d / "d_nested" / "meshes");
  const auto inner = batchEntry(d / "d_nested" / "meshes");  // named after the folder above, as import names it
  ASSERT_TRUE(inner);
  EXPECT_EQ(inner->name, "d_nested");
  const auto file = batchEntry(d / "c_meshes" / "x.stl");
  ASSERT_TRUE(file);
  EXPECT_EQ(file->name, "x");
  EXPECT_EQ(file->kind, Kind::Meshes);
  const auto json = batchEntry(d / "a_product" / "product.json");
  ASSERT_TRUE(json);
  EXPECT_EQ(json->name, "a_product");
  EXPECT_EQ(json->kind, Kind::Product);
  EXPECT_FALSE(batchEntry(d / "e_notes"));
  EXPECT_FALSE(batchEntry(d));
}

TEST(BatchList, AFolderOfProductsListsItsProductsInNameOrderAndLeavesOutTheRest) {
  const fs::path d = dataset();
  const BatchList l = readBatchList({d.string()});
  ASSERT_EQ(l.entries.size(), 4u);
  EXPECT_EQ(l.entries[0].name, "a_product");
  EXPECT_EQ(l.entries[1].name, "b_manifest");
  EXPECT_EQ(l.entries[2].name, "c_meshes");
  EXPECT_EQ(l.entries[3].name, "d_nested");
  ASSERT_EQ(l.ignored.size(), 1u);
  EXPECT_EQ(l.ignored[0].filename(), "e_notes");
}

TEST(BatchList, AListFileReadsPathsRelativeToItselfSkippingCommentsAndBlankLines) {
  const fs::path d = dataset();
  writeFile(d / "list.txt", "# the two I want\n\n  c_meshes  \n" + (d / "a_product").string() + "\n");
  const BatchList l = readBatchList({(d / "list.txt").string()});
  ASSERT_EQ(l.entries.size(), 2u);
  EXPECT_EQ(l.entries[0].name, "c_meshes");
  EXPECT_EQ(l.entries[0].source, d / "c_meshes");
  EXPECT_EQ(l.entries[1].name, "a_product");
}

TEST(BatchList, BadListsNameTheFileTheLineAndTheProblem) {
  const fs::path d = dataset();
  auto problem = [](const std::vector<std::string>& args) -> std::string {
    try {
      readBatchList(args);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(problem({(d / "missing").string()}), (d / "missing").string() + ": does not exist");
  writeFile(d / "list.txt", "a_product\n\ne_notes\n");
  EXPECT_NE(problem({(d / "list.txt").string()}).find("list.txt: line 3: " + (d / "e_notes").string() + " is not a product folder"),
            std::string::npos);
  writeFile(d / "list.txt", "a_product\nnowhere\n");
  EXPECT_NE(problem({(d / "list.txt").string()}).find("line 2: " + (d / "nowhere").string() + " does not exist"),
            std::string::npos);
  EXPECT_NE(problem({(d / "e_notes").string()}).find("none of its folders is one"), std::string::npos);
  // Two products of one name would write over each other's outputs.
  writeFile(d / "other" / "c_meshes" / "z.stl", "solid z\nendsolid z\n");
  EXPECT_NE(problem({d.string(), (d / "other").string()}).find("has the name of"), std::string::npos);
}

TEST(BatchList, SharesSplitTheListEvenlyAndCoverItOnce) {
  std::vector<BatchEntry> all;
  for (int i = 0; i < 7; ++i) all.push_back({"p" + std::to_string(i), "", Kind::Product, ""});
  std::vector<std::string> seen;
  for (std::size_t k = 1; k <= 3; ++k) {
    const auto share = batchShare(all, k, 3);
    EXPECT_GE(share.size(), 2u);
    EXPECT_LE(share.size(), 3u);
    for (const auto& e : share) seen.push_back(e.name);
  }
  std::sort(seen.begin(), seen.end());
  ASSERT_EQ(seen.size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)], "p" + std::to_string(i));
  EXPECT_EQ(batchShare(all, 1, 1).size(), 7u);
  EXPECT_TRUE(batchShare(all, 8, 8).empty());
}

}  // namespace
}  // namespace asmplan
