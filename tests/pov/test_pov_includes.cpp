// POV-Ray's standard include files: each is #included (after colors.inc, as
// scenes do; shapes2.inc also needs shapes.inc) and must parse; the test
// prints which parse and checks a few of the values they declare.
#include <filesystem>

#include "tests/pov/pov_test_util.h"

namespace lucent::pov {
namespace {

namespace fs = std::filesystem;
const fs::path kInclude = "/usr/share/povray-3.7/include";

std::string prelude_for(const std::string& name) {
  std::string s = "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#include \"colors.inc\"\n";
  if (name == "shapes2.inc") s += "#include \"shapes.inc\"\n";
  return s + "#include \"" + name + "\"\n";
}

TEST(PovIncludes, EveryStandardIncludeParses) {
  if (!fs::is_directory(kInclude)) GTEST_SKIP() << "POV-Ray's include files are not installed";
  int total = 0, parsed = 0;
  std::string failures;
  for (const auto& e : fs::directory_iterator(kInclude)) {
    if (e.path().extension() != ".inc") continue;
    ++total;
    std::string name = e.path().filename().string();
    std::string err = test::parse_error(prelude_for(name));
    if (err.empty()) ++parsed;
    else failures += "  " + name + ": " + err + "\n";
  }
  std::printf("standard includes: %d of %d parse\n%s", parsed, total, failures.c_str());
  EXPECT_GE(total, 30);
  EXPECT_EQ(parsed, total) << failures;
}

TEST(PovIncludes, TheCommonOnesDeclareWhatScenesUse) {
  if (!fs::is_directory(kInclude)) GTEST_SKIP() << "POV-Ray's include files are not installed";
  test::Parsed p(
      "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"
      "#include \"colors.inc\"\n#include \"finish.inc\"\n#include \"metals.inc\"\n#include \"golds.inc\"\n"
      "#include \"textures.inc\"\n#include \"glass.inc\"\n#include \"shapes.inc\"\n#include \"math.inc\"\n"
      "#include \"transforms.inc\"\n#include \"consts.inc\"\n#include \"strings.inc\"\n#include \"rand.inc\"\n"
      "#include \"stones.inc\"\n#include \"woods.inc\"\n"
      "#declare C = Orange;\n#declare A = VAngleD(x, y);\n#declare L = VLength5D(<3, 4, 0, 0, 0>);\n"
      "#declare S = VStr(<1, 2, 3>);\n#declare R = RRand(0, 1, seed(1));\n");
  const Value& red = p.get("Red");
  EXPECT_EQ(red.kind, Value::Kind::Color);
  EXPECT_DOUBLE_EQ(red.v[0], 1.0);
  EXPECT_DOUBLE_EQ(red.v[1], 0.0);
  EXPECT_DOUBLE_EQ(p.get("C").v[1], 0.5);
  EXPECT_EQ(p.get("T_Gold_1A").kind, Value::Kind::Texture);
  EXPECT_GT(p.get("T_Gold_1A").texture->finish.reflection_max.r, 0.0);
  EXPECT_EQ(p.get("Glass").kind, Value::Kind::Texture);
  EXPECT_EQ(p.get("Phong_Shiny").kind, Value::Kind::Finish);
  EXPECT_DOUBLE_EQ(p.get("Phong_Shiny").finish->phong, 1.0);
  EXPECT_EQ(p.get("Round_Box").kind, Value::Kind::Macro);
  EXPECT_NEAR(p.num("A"), 90.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.num("L"), 5.0);
  EXPECT_EQ(p.str("S"), "<1.000000,2.000000,3.000000>");
  EXPECT_GE(p.num("R"), 0.0);
  EXPECT_LE(p.num("R"), 1.0);
}

}  // namespace
}  // namespace lucent::pov
