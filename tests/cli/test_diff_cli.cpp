// Drives the built `lucent diff` binary: exit codes (0 / 1 / 2), the JSON keys,
// threshold options, --help, and the heatmap (never over an input). Skipped
// when the binary has not been built.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/image/image_io.h"
#include "tests/image/image_test_util.h"

namespace lucent {
namespace {

using test::ScratchDir;
using test::shell_quote;

// The built binary, or another one named by LUCENT_BINARY (e.g. while the
// full `lucent` does not link yet).
const std::string kLucent =
    std::getenv("LUCENT_BINARY") ? std::getenv("LUCENT_BINARY") : LUCENT_BINARY_DIR "/bin/lucent";

struct RunResult {
  int status;
  std::string out, err;
};

class DiffCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::fs::exists(kLucent)) GTEST_SKIP() << kLucent << " is not built";
    a_ = test::random_8bit_image(12, 9, 1);
    b_ = a_;
    b_.at(4, 6, 2) += b_.at(4, 6, 2) > 0.5f ? -3.0f / 255.0f : 3.0f / 255.0f;  // 3 codes
    write_image(file("a.png"), srgb_to_linear(a_));
    write_image(file("b.png"), srgb_to_linear(b_));
    write_image(file("c.png"), srgb_to_linear(a_));
    write_image(file("small.png"), Image(5, 5, 4, 0.5f));
  }

  // write_image encodes; give it the linear values whose encoding is `encoded`.
  static Image srgb_to_linear(const Image& encoded) {
    Image out = encoded;
    for (int y = 0; y < out.height; ++y)
      for (int x = 0; x < out.width; ++x)
        for (int c = 0; c < 3; ++c) out.at(x, y, c) = srgb_decode(encoded.at(x, y, c));
    return out;
  }

  std::string file(const std::string& name) const { return dir_.file(name); }

  RunResult diff(const std::string& args) const {
    std::string cmd = "cd " + shell_quote(dir_.path().string()) + " && " + shell_quote(kLucent) +
                      " diff " + args + " > out.txt 2> err.txt";
    RunResult r{test::run_shell(cmd), test::read_bytes(file("out.txt")),
                test::read_bytes(file("err.txt"))};
    return r;
  }

  ScratchDir dir_{"diffcli"};
  Image a_, b_;
};

TEST_F(DiffCli, IdenticalImagesPass) {
  RunResult r = diff("a.png c.png");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("PSNR"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SSIM"), std::string::npos) << r.out;
  EXPECT_EQ(diff("a.png c.png --fail-psnr 1000").status, 0);  // identical always passes
  EXPECT_EQ(diff("a.png c.png --fail-fraction 0").status, 0);
}

TEST_F(DiffCli, JsonHasTheDocumentedKeys) {
  RunResult r = diff("--json a.png b.png");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"rmse", "psnr", "mean_abs", "max_abs", "frac_over_1", "frac_over_2",
                          "ssim", "max_x", "max_y", "differing_pixels"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["max_x"], 4);
  EXPECT_EQ(j["max_y"], 6);
  EXPECT_EQ(j["differing_pixels"], 1);
  EXPECT_NEAR(j["max_abs"].get<double>(), 3.0 / 255.0, 1e-6);
  EXPECT_NEAR(j["frac_over_2"].get<double>(), 1.0 / (12 * 9 * 3), 1e-9);
  EXPECT_NEAR(j["frac_over_2_channels"][2].get<double>(), 1.0 / (12 * 9), 1e-9);
  EXPECT_NEAR(j["pixels_over_2"].get<double>(), 1.0 / (12 * 9), 1e-9);
  EXPECT_GT(j["psnr"].get<double>(), 40.0);
  EXPECT_LT(j["ssim"].get<double>(), 1.0);

  nlohmann::json same = nlohmann::json::parse(diff("a.png c.png --json").out);
  EXPECT_TRUE(same["psnr"].is_null());
  EXPECT_EQ(same["ssim"], 1.0);
  EXPECT_EQ(same["rmse"], 0.0);
}

TEST_F(DiffCli, FailPsnr) {
  EXPECT_EQ(diff("a.png b.png --fail-psnr 100").status, 1);
  EXPECT_EQ(diff("a.png b.png --fail-psnr 20").status, 0);
  RunResult r = diff("a.png b.png --fail-psnr=100 --json");
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(nlohmann::json::parse(r.out)["pass"].get<bool>());
}

TEST_F(DiffCli, FailFractionWithThreshold) {
  // One value of 324 differs, by exactly 3/255.
  EXPECT_EQ(diff("a.png b.png --fail-fraction 0").status, 1);     // T = 1
  EXPECT_EQ(diff("a.png b.png --fail-fraction 0.01").status, 0);  // 1/324 < 0.01
  EXPECT_EQ(diff("a.png b.png --fail-fraction 0 --fail-threshold 2").status, 1);
  EXPECT_EQ(diff("a.png b.png --fail-fraction 0 --fail-threshold 3").status, 0);  // not over 3
}

TEST_F(DiffCli, FailPixelsCountsPixelsNotValues) {
  // One pixel of 108 has one channel 3/255 off: 1/108 of the pixels, 1/324 of the values.
  EXPECT_EQ(diff("a.png b.png --fail-pixels 0.005").status, 1);
  EXPECT_EQ(diff("a.png b.png --fail-fraction 0.005").status, 0);
  EXPECT_EQ(diff("a.png b.png --fail-pixels 0.01").status, 0);
  EXPECT_EQ(diff("a.png b.png --fail-pixels 0 --fail-threshold 3").status, 0);
  RunResult r = diff("a.png b.png --fail-pixels 0 --fail-threshold 2 --json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NEAR(nlohmann::json::parse(r.out)["pixels_over_threshold"].get<double>(), 1.0 / 108,
              1e-9);
}

TEST_F(DiffCli, BadArgumentsAndFilesExitTwo) {
  for (const char* args :
       {"a.png", "a.png b.png c.png", "a.png missing.png", "a.png b.png --bogus",
        "a.png b.png --fail-psnr abc", "a.png b.png --fail-psnr", "a.png small.png",
        "a.png b.png --fail-fraction 2", "a.png b.png --fail-pixels -1",
        "a.png b.png --fail-threshold 2"}) {
    RunResult r = diff(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err.rfind("lucent diff: ", 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  EXPECT_NE(diff("a.png missing.png").err.find("missing.png"), std::string::npos);
}

TEST_F(DiffCli, Help) {
  RunResult r = diff("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: lucent diff"), std::string::npos);
  EXPECT_NE(r.out.find("--fail-threshold"), std::string::npos);
}

TEST_F(DiffCli, HeatmapIsWrittenButNeverOverAnInput) {
  RunResult r = diff("a.png b.png --heatmap heat.png");
  ASSERT_EQ(r.status, 0) << r.err;
  Image h = read_image(file("heat.png"));
  EXPECT_EQ(h.width, 12);
  EXPECT_EQ(h.height, 9);
  EXPECT_EQ(h.at(0, 0, 0), 0.0f);
  EXPECT_GT(h.at(4, 6, 0), 0.0f);

  std::string before = test::read_bytes(file("a.png"));
  test::fs::create_symlink(file("a.png"), file("link.png"));
  for (const char* out : {"a.png", "./b.png", "link.png"}) {
    RunResult bad = diff(std::string("a.png b.png --heatmap ") + out);
    EXPECT_EQ(bad.status, 2) << out;
    EXPECT_EQ(bad.err.rfind("lucent diff: ", 0), 0u) << bad.err;
  }
  EXPECT_TRUE(test::read_bytes(file("a.png")) == before);
}

// HDR statistics on EXR files: B is the reference; --block averages first.
TEST_F(DiffCli, RelativeErrorOfHdrImages) {
  Image ref(8, 8, 4, 1.0f), test = ref;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) {
        ref.at(x, y, c) = 4.0f;                             // beyond 0..1
        test.at(x, y, c) = (x + y) % 2 == 0 ? 4.5f : 3.5f;  // +-12.5%, no bias
      }
  write_image(file("ref.exr"), ref);
  write_image(file("test.exr"), test);
  RunResult r = diff("test.exr ref.exr --json");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["relative_l1"].get<double>(), 0.125, 1e-6);
  EXPECT_NEAR(j["bias"].get<double>(), 0.0, 1e-6);
  EXPECT_EQ(j["block"], 1);
  EXPECT_EQ(diff("test.exr ref.exr --fail-relative 0.1").status, 1);
  EXPECT_EQ(diff("test.exr ref.exr --fail-relative 0.13").status, 0);
  EXPECT_EQ(diff("test.exr ref.exr --fail-mean-relative 0.1").status, 1);
  // A checkerboard averages out over 2x2 blocks.
  RunResult blocked = diff("test.exr ref.exr --block 2 --fail-relative 1e-6 --json");
  EXPECT_EQ(blocked.status, 0) << blocked.out;
  nlohmann::json jb = nlohmann::json::parse(blocked.out);
  EXPECT_EQ(jb["width"], 4);
  EXPECT_EQ(jb["block"], 2);
  EXPECT_NE(diff("test.exr ref.exr").out.find("relative L1"), std::string::npos);
  EXPECT_EQ(diff("test.exr ref.exr --block 0").status, 2);
  EXPECT_EQ(diff("test.exr ref.exr --epsilon 0").status, 2);
}

}  // namespace
}  // namespace lucent
