// Reference image tests: renders the C++ twin of every reference .pov scene
// with one centre sample per pixel (POV-Ray -A) and with adaptive
// antialiasing (+A0.3 +AM1 +R3 -J), writes it beside POV-Ray's own
// render (made by reference/render_povray.sh, the `reference_povray_renders`
// CTest fixture), with an error heatmap, and requires PSNR >= 40 dB against it.
// Without POV-Ray's images the tests skip, saying why.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "core/image/image_io.h"
#include "core/image/image_metrics.h"
#include "core/render/renderer.h"
#include "reference/builtin_scenes.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr double kMinPsnr = 40.0;
// Heatmap: white at an error of 0.1 (about 25/255) and above.
constexpr double kHeatmapScale = 0.1;

// Where reference/render_povray.sh put POV-Ray's images (LUCENT_POVRAY_REFS
// overrides the build folder's default).
fs::path povray_dir() {
  if (const char* env = std::getenv("LUCENT_POVRAY_REFS"); env && *env) return fs::path(env);
  return fs::path(LUCENT_BINARY_DIR) / "reference" / "povray";
}

// The scenes that have a POV-Ray twin, by name.
std::vector<std::string> reference_names() {
  std::vector<std::string> names;
  for (const BuiltinScene& s : builtin_scenes())
    if (s.has_pov_twin) names.push_back(s.name);
  return names;
}

// Film (linear RGBA) to an Image for write_image.
Image film_to_image(const Film& film) {
  const auto& px = film.pixels();
  return Image::from_interleaved(film.width(), film.height(), 4, px.empty() ? nullptr : &px[0].x);
}

std::string format_diff(const ImageDiff& d) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "PSNR %s dB, RMSE %.5f, max |d| %.4f at (%d, %d), %.3f%% of values > 2/255, "
                "SSIM %.5f, %lld pixels differ",
                d.psnr ? std::to_string(*d.psnr).c_str() : "inf", d.rmse, d.max_abs, d.max_x,
                d.max_y, 100.0 * d.frac_over_2, d.ssim, static_cast<long long>(d.differing_pixels));
  return buf;
}

class ReferenceImage : public ::testing::TestWithParam<std::string> {
 protected:
  // Renders the twin with `aa` and compares it with POV-Ray's `<name><suffix>.png`.
  void compare_with_povray(const AaSettings& aa, const std::string& suffix) {
    const std::string& name = GetParam();
    const BuiltinScene* scene = find_builtin_scene(name);
    ASSERT_NE(scene, nullptr) << name;
    const fs::path dir = povray_dir();
    const fs::path pov_png = dir / (name + suffix + ".png");
    if (!fs::exists(pov_png))
      GTEST_SKIP() << "no POV-Ray reference " << pov_png.string()
                   << " (run reference/render_povray.sh, or ctest, whose "
                      "reference_povray_renders fixture makes it; it needs povray)";
    SceneDesc desc = scene->build();
    RenderSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.aa = aa;
    RenderStats stats;
    Film film = render_scene(desc, settings, &stats);
    ASSERT_EQ(film.width(), kWidth);
    ASSERT_EQ(film.height(), kHeight);
    // Write ours as POV-Ray writes its PNGs, and compare what the files hold.
    const fs::path ours_png = dir / (name + suffix + "_lucent.png");
    write_image(ours_png.string(), film_to_image(film));
    Image ours = read_image(ours_png.string());
    Image theirs = read_image(pov_png.string());
    ASSERT_TRUE(ours.same_size(theirs))
        << "POV-Ray image is " << theirs.size_str() << ", ours " << ours.size_str();
    const fs::path heat_png = dir / (name + suffix + "_diff.png");
    write_image(heat_png.string(), diff_heatmap(theirs, ours, kHeatmapScale));
    ImageDiff diff = compare_images(theirs, ours);
    std::printf("[ reference ] %-26s %s; render %.3f s, %.2f M rays\n", (name + suffix).c_str(),
                format_diff(diff).c_str(), stats.seconds, stats.total_rays() * 1e-6);
    RecordProperty("psnr", diff.psnr ? std::to_string(*diff.psnr) : "inf");
    RecordProperty("render_seconds", std::to_string(stats.seconds));
    if (diff.identical()) return;
    EXPECT_GE(*diff.psnr, kMinPsnr) << name << suffix << ": " << format_diff(diff)
                                    << "\n  POV-Ray: " << pov_png.string()
                                    << "\n  Lucent:  " << ours_png.string()
                                    << "\n  heatmap: " << heat_png.string();
  }
};

// POV-Ray -A: one sample at each pixel centre.
TEST_P(ReferenceImage, MatchesPovRayWithoutAntialiasing) {
  AaSettings aa;
  aa.mode = AaSettings::Mode::None;
  compare_with_povray(aa, "");
}

// POV-Ray +A0.3 +AM1 +R3 -J: adaptive supersampling method 1, which makes the
// same sample decisions in both renderers.
TEST_P(ReferenceImage, MatchesPovRayWithAdaptiveAntialiasing) {
  AaSettings aa;
  aa.mode = AaSettings::Mode::Adaptive;
  aa.threshold = 0.3;
  aa.depth = 3;
  aa.jitter = false;
  compare_with_povray(aa, "_aa");
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReferenceImage, ::testing::ValuesIn(reference_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// Every registered twin names a .pov file that exists (checker_mirror_dN are
// checker_mirror.pov with Declare=Depth=N).
TEST(ReferenceScenes, EveryTwinHasItsPovFile) {
  const fs::path scenes = fs::path(LUCENT_SOURCE_DIR) / "reference" / "scenes";
  std::vector<std::string> names = reference_names();
  ASSERT_FALSE(names.empty());
  for (const std::string& name : names) {
    std::string stem = name;
    if (stem.rfind("checker_mirror_d", 0) == 0) stem = "checker_mirror";
    EXPECT_TRUE(fs::exists(scenes / (stem + ".pov"))) << name;
  }
}

// The twins build without throwing, and each has a camera, lights and objects.
TEST(ReferenceScenes, TwinsBuild) {
  for (const std::string& name : reference_names()) {
    SceneDesc desc = find_builtin_scene(name)->build();
    EXPECT_FALSE(desc.lights.empty()) << name;
    EXPECT_FALSE(desc.objects.empty()) << name;
    EXPECT_DOUBLE_EQ(desc.globals.assumed_gamma, 1.0) << name;
    for (const ObjectDesc& o : desc.objects)
      EXPECT_GE(o.material, 0) << name << ": top-level object " << o.name << " has no texture";
  }
}

// checker_mirror_dN is the .pov's `Declare=Depth=N`: max_trace_level N.
TEST(ReferenceScenes, CheckerMirrorDepths) {
  for (int d = 1; d <= 6; ++d) {
    const BuiltinScene* s = find_builtin_scene("checker_mirror_d" + std::to_string(d));
    ASSERT_NE(s, nullptr) << d;
    EXPECT_EQ(s->build().globals.max_trace_level, d);
  }
}

}  // namespace
}  // namespace lucent
