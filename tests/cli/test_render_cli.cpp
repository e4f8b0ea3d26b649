// Drives the built `lucent render`: the demo scene, statistics JSON, output
// formats, and the promises about bad input (one-line error, non-zero exit,
// nothing the user owns overwritten). Skipped when the binary is not built.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/image/image_io.h"
#include "tests/image/image_test_util.h"
#include "tests/cli/cli_test_util.h"

namespace lucent {
namespace {

namespace fs = test::fs;
const std::string& kLucent = test::kLucentBinary;
using test::CliRun;

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kLucent)) GTEST_SKIP() << kLucent << " is not built";
  }
  CliRun run(const std::string& args) const { return test::run_lucent(dir_, args); }
  static int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

  test::ScratchDir dir_{"rendercli"};
};

TEST_F(RenderCli, DemoSceneWithStatistics) {
  CliRun r = run("render --demo -o demo.png --width 64 --height 48 --stats-json stats.json");
  ASSERT_EQ(r.status, 0) << r.err;
  Image img = read_image(dir_.file("demo.png"));
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
  EXPECT_NE(r.out.find("Mrays/s"), std::string::npos);
  EXPECT_NE(r.out.find("shadow"), std::string::npos);
  nlohmann::json js = nlohmann::json::parse(test::read_bytes(dir_.file("stats.json")));
  EXPECT_EQ(js["rays"]["camera"].get<int>(), 64 * 48);
  EXPECT_GT(js["rays"]["shadow"].get<int>(), 0);
  EXPECT_GT(js["mrays_per_second"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(js["samples_per_pixel"].get<double>(), 1.0);
}

// POV-Ray radiosity renders through the irradiance cache by default and
// gathers at every point with --radiosity-reference (or --radiosity-samples).
TEST_F(RenderCli, RadiosityCacheAndReference) {
  test::write_bytes(dir_.file("rad.pov"),
                    "#version 3.7;\n"
                    "global_settings { assumed_gamma 1 radiosity { count 40 recursion_limit 1 } }\n"
                    "camera { location <0, 1.6, -4.5> look_at <0, 0.6, 0> }\n"
                    "light_source { <-30, 50, -20> color rgb 0.9 }\n"
                    "sky_sphere { pigment { rgb <0.5, 0.6, 1.0> } }\n"
                    "plane { y, 0 pigment { rgb <0.85, 0.55, 0.25> } finish { diffuse 0.7 } }\n"
                    "sphere { <0, 0.8, 0>, 0.8 pigment { rgb 0.9 } finish { diffuse 0.8 } }\n");
  CliRun cache = run("render rad.pov -o c.png --width 40 --height 30 --stats-json c.json");
  ASSERT_EQ(cache.status, 0) << cache.err;
  EXPECT_NE(cache.out.find("rad. cache"), std::string::npos) << cache.out;
  nlohmann::json c = nlohmann::json::parse(test::read_bytes(dir_.file("c.json")));
  EXPECT_GT(c["radiosity_cache"]["gathered"].get<int>(), 0);
  EXPECT_GT(c["radiosity_cache"]["pretrace_passes"].get<int>(), 0);
  for (const char* flag : {"--radiosity-reference", "--radiosity-samples 16"}) {
    CliRun ref =
        run(std::string("render rad.pov -o r.png --width 40 --height 30 --stats-json r.json ") + flag);
    ASSERT_EQ(ref.status, 0) << ref.err;
    nlohmann::json r = nlohmann::json::parse(test::read_bytes(dir_.file("r.json")));
    EXPECT_EQ(r["radiosity_cache"]["gathered"].get<int>(), 0) << flag;
    EXPECT_GT(r["rays"]["radiosity"].get<int>(), 0) << flag;
  }
}

TEST_F(RenderCli, NoSceneRendersTheDemoAndSaysSo) {
  CliRun r = run("render -o d.png --width 16 --height 12 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("demo"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_.file("d.png")));
  EXPECT_TRUE(r.out.empty());  // --quiet
}

TEST_F(RenderCli, NoArgumentsRenderTheDemoWithoutOverwriting) {
  test::write_bytes(dir_.file("demo.png"), "mine");
  CliRun r = run("");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("demo-1.png"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_bytes(dir_.file("demo.png")), "mine");
  EXPECT_EQ(read_image(dir_.file("demo-1.png")).width, 320);
}

TEST_F(RenderCli, ExrIsLinearAndSpp) {
  CliRun r = run("render --demo -o d.exr --width 16 --height 12 --spp 4 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  Image img = read_image(dir_.file("d.exr"));
  EXPECT_EQ(img.width, 16);
  float maxv = 0.0f;
  for (float v : img.pixels) maxv = std::max(maxv, v);
  EXPECT_GT(maxv, 0.0f);
}

TEST_F(RenderCli, PovCompatIsTheDefaultForPovScenes) {
  test::write_bytes(dir_.file("s.pov"),
                    "#version 3.7; global_settings { assumed_gamma 1 }\n"
                    "camera { location -3*z look_at 0 } light_source { <2, 3, -4> rgb 1 }\n"
                    "sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } finish { phong 0.6 } }\n");
  ASSERT_EQ(run("render s.pov -o a.png --width 32 --height 24 --quiet").status, 0);
  CliRun r = run("render s.pov -o b.png --width 32 --height 24 --quiet --pov-compat");
  ASSERT_EQ(r.status, 0) << r.err;
  Image a = read_image(dir_.file("a.png")), b = read_image(dir_.file("b.png"));
  EXPECT_EQ(a.pixels, b.pixels);
}

TEST_F(RenderCli, BadArgumentsGiveOneLineErrors) {
  for (const char* args : {"render --demo -o x.png --width 0", "render --demo -o x.png --width abc",
                           "render --demo -o x.png --aa sometimes", "render --demo -o x.png --bogus",
                           "render --demo", "render --demo -o x.png --spp", "frobnicate"}) {
    CliRun r = run(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_FALSE(fs::exists(dir_.file("x.png"))) << args;
    if (std::string(args) != "frobnicate") {
      EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    }
  }
}

TEST_F(RenderCli, MissingSceneFileIsAnError) {
  CliRun r = run("render no_such_scene.pov -o x.png");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no_such_scene.pov"), std::string::npos);
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST_F(RenderCli, UnwritableOutputKeepsNothingHalfWritten) {
  CliRun r = run("render --demo -o no_such_dir/x.png --width 8 --height 8 --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no_such_dir/x.png"), std::string::npos);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  // An existing good image survives a failed render (bad option after it).
  ASSERT_EQ(run("render --demo -o keep.png --width 8 --height 8 --quiet").status, 0);
  std::string before = test::read_bytes(dir_.file("keep.png"));
  EXPECT_NE(run("render --builtin no_such_scene -o keep.png --quiet").status, 0);
  EXPECT_EQ(test::read_bytes(dir_.file("keep.png")), before);
  EXPECT_EQ(dir_.entries(), (std::vector<std::string>{"err.txt", "keep.png", "out.txt"}));
}

TEST_F(RenderCli, NeverWritesOverTheSceneFile) {
  test::write_bytes(dir_.file("scene.pov"), "sphere { 0, 1 }\n");
  CliRun r = run("render scene.pov -o scene.pov");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(test::read_bytes(dir_.file("scene.pov")), "sphere { 0, 1 }\n");
}

// The shipped `lucent` holds no test fixtures: its only built-in scene is the
// demo. `lucent-ref` (the tests' and the report tool's) adds the reference
// scenes and renders them.
TEST_F(RenderCli, ListsBuiltinScenes) {
  CliRun r = run("render --list-builtins");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("demo"), std::string::npos);
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_EQ(r.out.find("checker_mirror_d3"), std::string::npos);
  CliRun missing = run("render --builtin checker_mirror_d3 -o x.png --quiet");
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.err.find("unknown built-in scene 'checker_mirror_d3'"), std::string::npos) << missing.err;
  CliRun ref = test::run_lucent(dir_, "render --list-builtins", test::kLucentRefBinary);
  ASSERT_EQ(ref.status, 0);
  EXPECT_NE(ref.out.find("demo"), std::string::npos);
  EXPECT_NE(ref.out.find("checker_mirror_d3"), std::string::npos);
  EXPECT_EQ(test::run_lucent(dir_, "render --builtin checker_mirror_d3 -o ref.png --width 16 --height 12 --quiet",
                             test::kLucentRefBinary).status, 0);
}

}  // namespace
}  // namespace lucent
