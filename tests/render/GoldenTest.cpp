// The renderer's golden images drawn from code: a thumbnail, and the fonts
// every golden is drawn with. The scenes a command draws are compared with
// their goldens in SceneGoldenTest.cpp; here a diagram is drawn twice to show
// that its pixels repeat.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "app/DiagramRequest.hpp"
#include "core/graph/ProductAnalysis.hpp"
#include "core/model/Synthetic.hpp"
#include "render/diagram/Diagram.hpp"
#include "render/picture/Fonts.hpp"
#include "render/picture/Thumbnails.hpp"
#include "tests/support/GoldenImage.hpp"
#include "tests/support/SimpleProduct.hpp"
#include "tests/support/TestProducts.hpp"

namespace asmplan {
namespace {

// The scene `asmplan render` draws for these specs (same options, same pixels).
render::DiagramOptions scene(const AndOrGraph& g, const Product& p, const app::DiagramRequest& r) {
  std::string reason;
  auto o = app::diagramOptions(g, p, r, reason);
  EXPECT_EQ(reason, "");
  return o;
}

render::Image simpleDiagram(const std::vector<std::string>& specs) {
  return render::renderDiagramImage(test::simpleAnalysis().product(), test::simpleGraph(),
                                    scene(test::simpleGraph(), test::simpleAnalysis().product(), {specs, ""}));
}

// The fonts are found in one place and read by their own name tables: this
// machine's are the ones the goldens were drawn with, and a failure would say
// so when they are not.
TEST(Golden, DrawnWithTheRecordedFonts) {
  const std::string fonts = render::fontsDescription();
  EXPECT_EQ(fonts, "DejaVu Sans Version 2.37; DejaVu Sans Bold Version 2.37");
  EXPECT_EQ(test::recordedFonts(), fonts) << test::fontsNote(test::recordedFonts(), fonts);
  EXPECT_EQ(test::fontsNote(fonts, fonts), "");
  EXPECT_NE(test::fontsNote("DejaVu Sans Version 2.35", fonts).find("a different font version"), std::string::npos);
  EXPECT_EQ(render::trueTypeName(test::sourceRoot().string() + "/README.md"), "") << "not a font";
  EXPECT_EQ(render::trueTypeName("/nonexistent.ttf"), "");
  // A font file cut short is not read past its end.
  const std::filesystem::path cut = std::filesystem::temp_directory_path() / "asmplan-cut-font.ttf";
  for (std::size_t bytes : {4u, 12u, 200u, 5000u}) {
    std::ifstream in(render::fontPath(render::FontFace::Regular), std::ios::binary);
    std::string head(bytes, '\0');
    in.read(head.data(), static_cast<std::streamsize>(bytes));
    std::ofstream(cut, std::ios::binary) << head;
    EXPECT_EQ(render::trueTypeName(cut.string()), "") << bytes << " bytes";
  }
  std::filesystem::remove(cut);
}

TEST(Golden, DiagramPixelsRepeat) {
  EXPECT_EQ(simpleDiagram({"best"}).rgba, simpleDiagram({"best"}).rgba) << "pixels differ from one run to the next";
}

TEST(Golden, Thumbnail) {
  render::ThumbnailRenderer r(test::simpleAnalysis().product(), 192);
  const auto img = r.render(test::simpleAnalysis().product().allParts());
  EXPECT_EQ(img.width, 192);
  EXPECT_TRUE(test::matchesGolden(img, "simple-thumbnail"));
}

TEST(GoldenHelper, CountsPixelsOverTheThreshold) {
  render::Image a(4, 4), b(4, 4);
  for (auto& v : a.rgba) v = 100;
  b = a;
  b.at(1, 1)[0] = 103;  // over 2 levels
  b.at(2, 2)[1] = 102;  // within
  const auto d = test::compareImages(a, b, 2);
  EXPECT_TRUE(d.sameSize);
  EXPECT_EQ(d.differing, 1u);
  EXPECT_FALSE(test::compareImages(a, render::Image(3, 4), 2).sameSize);
}

}  // namespace
}  // namespace asmplan
