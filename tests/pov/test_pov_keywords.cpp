// The SDL keyword table (importers/pov/pov_keywords.h): one table gives the
// reserved words, the shapes, pattern words, functions and the fuzzing
// dictionary. POV-Ray 3.7 refuses `#declare lathe = 1;` as it refuses
// `#declare sphere = 1;`, and so does Lucent now; the words POV-Ray lets a
// scene declare stay declarable.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "importers/pov/pov_keywords.h"
#include "tests/pov/pov_test_util.h"

namespace lucent::pov {
namespace {

using test::parse_error;

// The message without its location (file:line:column: error: ...).
std::string message_of(const std::string& error) {
  size_t at = error.find("error: ");
  return at == std::string::npos ? error : error.substr(at);
}

TEST(PovKeywords, EveryReservedShapeIsRefusedLikeSphere) {
  std::string sphere = message_of(parse_error("#declare sphere = 1;"));
  ASSERT_NE(sphere.find("'sphere' is a reserved word"), std::string::npos) << sphere;
  for (const char* w :
       {"lathe", "prism", "sor", "blob", "superellipsoid", "height_field", "quadric", "isosurface",
        "text", "sphere_sweep", "julia_fractal", "bicubic_patch"}) {
    std::string e = message_of(parse_error(std::string("#declare ") + w + " = 1;"));
    std::string want = sphere;
    want.replace(want.find("sphere"), 6, w);
    EXPECT_EQ(e, want) << w;
    EXPECT_NE(message_of(parse_error(std::string("#local ") + w + " = 1;")).find("reserved"),
              std::string::npos)
        << w;
  }
}

TEST(PovKeywords, WordsPovRayLetsASceneDeclareStayDeclarable) {
  // Checked against POV-Ray 3.7.0.10: these parse there (and here).
  for (const char* w : {"tau", "image_width", "frame_number", "clock_delta", "lemon", "grey"})
    EXPECT_EQ(parse_error(std::string("#declare ") + w + " = 1;"), "") << w;
}

TEST(PovKeywords, TheTableIsSortedUniqueAndEveryWordHasARole) {
  const auto& t = keyword_table();
  ASSERT_GT(t.size(), 400u);
  for (size_t i = 1; i < t.size(); ++i) EXPECT_LT(t[i - 1].word, t[i].word) << t[i].word;
  for (const Keyword& k : t) {
    EXPECT_EQ(keyword_roles(k.word), k.roles | kKnown) << k.word;
    EXPECT_FALSE((k.roles & kShape) && (k.roles & kUnsupportedShape)) << k.word;
    EXPECT_TRUE(!(k.roles & kPatternModifier) || (k.roles & kUnsupportedPattern)) << k.word;
  }
  EXPECT_EQ(keyword_roles("no_such_word"), 0u);
}

TEST(PovKeywords, TheParserUsesTheTablesRoles) {
  EXPECT_TRUE(has_role("sphere", kShape));
  EXPECT_TRUE(has_role("isosurface", kUnsupportedShape));
  EXPECT_TRUE(has_role("crackle", kUnsupportedPattern));
  EXPECT_TRUE(has_role("warp", kPatternModifier));
  EXPECT_TRUE(has_role("vlength", kFunction));
  EXPECT_TRUE(has_role("rgbft", kColourStart));
  EXPECT_TRUE(has_role("while", kDirective | kReserved));
  // A shape the table calls unsupported is skipped with a warning, not an error.
  EXPECT_EQ(parse_error("isosurface { function { x } }\n"), "");
  // A function the table names is callable.
  test::Parsed p("#declare L = vlength(<3, 4, 0>);\n");
  EXPECT_DOUBLE_EQ(p.num("L"), 5.0);
}

TEST(PovKeywords, TheFuzzDictionaryHoldsEveryWord) {
  std::ifstream in(std::string(LUCENT_SOURCE_DIR) + "/tests/fuzz/sdl.dict");
  ASSERT_TRUE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string dict = ss.str();
  for (const Keyword& k : keyword_table())
    EXPECT_NE(dict.find("kw_" + std::string(k.word) + "=\"" + std::string(k.word) + "\""),
              std::string::npos)
        << k.word;
  for (std::string_view d : keywords_with(kDirective))
    EXPECT_NE(dict.find("=\"#" + std::string(d) + " \""), std::string::npos) << d;
}

}  // namespace
}  // namespace lucent::pov
