#include "core/model/Synthetic.hpp"

#include <gtest/gtest.h>

#include "core/support/InputError.hpp"

namespace asmplan {
namespace {

std::string specError(const std::string& spec) {
  try {
    syntheticProduct(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Synthetic, FamiliesHaveTheirLiaisons) {
  EXPECT_EQ(syntheticProduct("complete:6").liaisons.size(), 15u);
  EXPECT_EQ(syntheticProduct("chain:6").liaisons.size(), 5u);
  EXPECT_EQ(syntheticProduct("star:6").liaisons.size(), 5u);
  const Product p = syntheticProduct("chain:3");
  EXPECT_EQ(p.parts[0].name, "p1");
  EXPECT_FALSE(p.hasGeometry);
}

TEST(Synthetic, RandomIsConnectedDeterministicAndHasTheAskedDegree) {
  const Product a = syntheticProduct("random:20:3:7");
  const Product b = syntheticProduct("random:20:3:7");
  const Product c = syntheticProduct("random:20:3:8");
  EXPECT_EQ(a.liaisons.size(), 30u);
  ASSERT_EQ(a.liaisons.size(), b.liaisons.size());
  bool same = true, differs = false;
  for (std::size_t k = 0; k < a.liaisons.size(); ++k) {
    same = same && a.liaisons[k].a == b.liaisons[k].a && a.liaisons[k].b == b.liaisons[k].b;
    differs = differs || a.liaisons[k].a != c.liaisons[k].a || a.liaisons[k].b != c.liaisons[k].b;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
  EXPECT_EQ(liaisonComponents(a).size(), 1u);
}

TEST(Synthetic, MalformedSpecsAreNamed) {
  EXPECT_NE(specError("complete").find("expected complete:N"), std::string::npos);
  EXPECT_NE(specError("complete:x").find("N must be an integer"), std::string::npos);
  EXPECT_NE(specError("chain:0").find("N must lie in [1, 512]"), std::string::npos);
  EXPECT_NE(specError("chain:513").find("N must lie in [1, 512]"), std::string::npos);
  EXPECT_NE(specError("ring:5").find("unknown family \"ring\""), std::string::npos);
  EXPECT_NE(specError("random:10:30:1").find("average degree"), std::string::npos);
  EXPECT_NE(specError("random:10:3").find("expected random:N:DEGREE:SEED"), std::string::npos);
  // The message names the spec's source: "synthetic" unless the caller says
  // (the command line names its option).
  EXPECT_EQ(specError("complete:x").rfind("synthetic: \"complete:x\": ", 0), 0u) << specError("complete:x");
  try {
    syntheticProduct("complete:x", "--synthetic");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--synthetic: \"complete:x\": ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace asmplan
