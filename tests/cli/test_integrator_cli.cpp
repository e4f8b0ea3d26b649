// Drives `lucent render` on a physically based scene (the committed Cycles
// suite's glass.glb): --explain and the auto choice, forcing either
// integrator, refusing the path tracer on a POV-Ray-only scene, bad values,
// and --progressive ending on the one-pass image. Skipped when the binary is
// not built.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/image/image_io.h"
#include "tests/image/image_test_util.h"

namespace lucent {
namespace {

namespace fs = test::fs;
const std::string kLucent = LUCENT_BINARY_DIR "/bin/lucent";
const std::string kGlass = LUCENT_SOURCE_DIR "/reference/cycles/scenes/glass.glb";
const std::string kSmall = " --width 40 --height 30 --spp 4 --env-color 0,0,0 --quiet";

class IntegratorCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kLucent)) GTEST_SKIP() << kLucent << " is not built";
  }
  int run(const std::string& args) {
    std::string cmd = "cd " + test::shell_quote(dir_.path().string()) + " && " +
                      test::shell_quote(kLucent) + " " + args + " > out.txt 2> err.txt";
    int status = test::run_shell(cmd);
    out_ = test::read_bytes(dir_.file("out.txt"));
    err_ = test::read_bytes(dir_.file("err.txt"));
    return status;
  }
  nlohmann::json stats() const {
    return nlohmann::json::parse(test::read_bytes(dir_.file("stats.json")));
  }

  test::ScratchDir dir_{"integratorcli"};
  std::string out_, err_;
};

TEST_F(IntegratorCli, AutoExplainsWhyItPathTraces) {
  ASSERT_EQ(run("render " + test::shell_quote(kGlass) + " -o g.exr --explain --stats-json stats.json" +
                kSmall),
            0)
      << err_;
  EXPECT_NE(out_.find("integrator: path"), std::string::npos) << out_;
  EXPECT_NE(out_.find("diffuse interreflection"), std::string::npos) << out_;
  EXPECT_NE(out_.find("physically based transmission"), std::string::npos) << out_;
  nlohmann::json js = stats();
  EXPECT_EQ(js["integrator"], "path");
  EXPECT_EQ(js["path_spp"].get<int>(), 4);
  EXPECT_EQ(read_image(dir_.file("g.exr")).width, 40);
}

TEST_F(IntegratorCli, EitherIntegratorCanBeForced) {
  ASSERT_EQ(run("render " + test::shell_quote(kGlass) +
                " -o w.png --integrator whitted --stats-json stats.json" + kSmall),
            0)
      << err_;
  EXPECT_EQ(stats()["integrator"], "whitted");
  ASSERT_EQ(run("render --demo -o d.png --integrator auto --stats-json stats.json --quiet"), 0);
  EXPECT_EQ(stats()["integrator"], "whitted");
}

TEST_F(IntegratorCli, PathOnAPovRayOnlySceneIsRefusedWithTheReason) {
  EXPECT_EQ(run("render --demo -o d.png --integrator path --quiet"), 1);
  EXPECT_NE(err_.find("physically based"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(dir_.file("d.png")));
  EXPECT_EQ(run("render --demo -o d.png --integrator photon"), 2);
  EXPECT_NE(err_.find("whitted, path or auto"), std::string::npos) << err_;
  EXPECT_EQ(run("render --demo -o d.png --max-diffuse -1"), 2);
}

TEST_F(IntegratorCli, ProgressiveEndsOnTheOnePassImage) {
  ASSERT_EQ(run("render " + test::shell_quote(kGlass) + " -o one.exr --integrator path" + kSmall), 0)
      << err_;
  ASSERT_EQ(run("render " + test::shell_quote(kGlass) + " -o prog.exr --progressive" + kSmall), 0)
      << err_;
  Image a = read_image(dir_.file("one.exr")), b = read_image(dir_.file("prog.exr"));
  ASSERT_TRUE(a.same_size(b));
  double worst = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    worst = std::max(worst, double(std::fabs(a.pixels[i] - b.pixels[i])));
  EXPECT_LT(worst, 1e-3);  // half-float EXR: the same sums, divided once
}

TEST_F(IntegratorCli, AutoPicksPathSamplesFromAPilotAndExplainsEveryDecision) {
  ASSERT_EQ(run("render " + test::shell_quote(kGlass) +
                " -o a.exr --auto --explain --width 40 --height 30 --env-color 0,0,0 --quiet"
                " --stats-json stats.json"),
            0)
      << err_;
  nlohmann::json js = stats();
  EXPECT_TRUE(js["auto"].get<bool>());
  int spp = js["path_spp"].get<int>();
  EXPECT_GE(spp, 16);
  EXPECT_LE(spp, 4096);
  EXPECT_EQ(spp & (spp - 1), 0) << spp;  // a power of two
  std::vector<std::string> topics;
  for (const auto& d : js["decisions"]) topics.push_back(d["topic"]);
  for (const char* t : {"integrator", "samples per pixel", "bounce limits", "acceleration", "shapes", "passes"}) {
    EXPECT_NE(std::find(topics.begin(), topics.end(), t), topics.end()) << t;
    EXPECT_NE(out_.find(std::string(t) + ":"), std::string::npos) << t << "\n" << out_;
  }
  EXPECT_NE(out_.find("pilots at 16 spp"), std::string::npos) << out_;
  // Given samples are kept.
  ASSERT_EQ(run("render " + test::shell_quote(kGlass) + " -o b.exr --auto --stats-json stats.json" + kSmall), 0)
      << err_;
  EXPECT_EQ(stats()["path_spp"].get<int>(), 4);
}

TEST_F(IntegratorCli, AutoInPovRayStyleChoosesAntialiasingUnlessASwitchGivesIt) {
  const std::string scene = test::shell_quote(LUCENT_SOURCE_DIR "/reference/pov/scenes/whitted_classic.pov");
  ASSERT_EQ(run(scene + " +W48 +H36 +Oa.png --auto --quiet --stats-json=stats.json"), 0) << err_;
  nlohmann::json js = stats();
  std::string aa;
  for (const auto& d : js["decisions"])
    if (d["topic"] == "antialiasing") aa = d["choice"];
  EXPECT_EQ(aa.rfind("adaptive, method 1, threshold 0.1, depth 3", 0), 0u) << aa;
  EXPECT_GT(js["pov_samples"].get<int>(), 0);  // it did supersample
  ASSERT_EQ(run(scene + " +W48 +H36 -A +Ob.png --auto --quiet --stats-json=stats.json"), 0) << err_;
  js = stats();
  for (const auto& d : js["decisions"])
    if (d["topic"] == "antialiasing") EXPECT_EQ(d["choice"], "as asked");
  EXPECT_EQ(js["pov_samples"].get<int>(), 0);
}

}  // namespace
}  // namespace lucent
