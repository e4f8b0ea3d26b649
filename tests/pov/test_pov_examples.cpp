// A few of POV-Ray's own sample scenes (those using only supported features)
// load through the importer and render like the real povray: the scene is
// rendered by both at 160x120 without antialiasing and compared. Skips when
// povray or its sample scenes are not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/image/image.h"
#include "core/image/image_io.h"
#include "core/image/image_metrics.h"
#include "core/render/renderer.h"
#include "importers/pov/pov_importer.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;
const fs::path kSamples = "/usr/share/povray-3.7/scenes";

struct Sample {
  const char* path;
  double min_psnr;  // identical renders pass any threshold
};

// Measured when this test was written: all identical except sombrero (88 dB).
const Sample kSamplesToRender[] = {
    {"language/macros/macro1.pov", 60.0},
    {"language/macros/macro2.pov", 60.0},  // parameters passed by reference
    {"language/macros/macro3.pov", 60.0},
    {"language/macros/local.pov", 60.0},
    {"templates/Basic_Scenes/Orthographic_scene.pov", 60.0},
    {"advanced/bwstripe.pov", 60.0},
    {"advanced/sombrero.pov", 60.0},
};

TEST(PovExamples, SampleScenesRenderLikePovRay) {
  if (!fs::is_directory(kSamples) || std::system("command -v povray >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "povray or its sample scenes are not installed";
  fs::path out = fs::path(LUCENT_BINARY_DIR) / "tests" / "pov_examples";
  fs::create_directories(out);
  for (const Sample& s : kSamplesToRender) {
    SCOPED_TRACE(s.path);
    fs::path scene = kSamples / s.path;
    if (!fs::exists(scene)) continue;
    fs::path ref = out / (scene.stem().string() + "_povray.png");
    std::string cmd = "cd '" + scene.parent_path().string() + "' && povray -i'" + scene.filename().string() +
                      "' +W160 +H120 -A -J -D -GA -V +O'" + ref.string() + "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    PovOptions opts;
    opts.warning_sink = [](const PovWarning&) {};
    SceneDesc desc = load_pov_scene(scene.string(), opts);
    RenderSettings rs;
    rs.width = 160;
    rs.height = 120;
    rs.threads = 2;
    Film film = render_scene(desc, rs);
    Image mine = Image::from_interleaved(film.width(), film.height(), 4,
                                         reinterpret_cast<const float*>(film.pixels().data()));
    fs::path lucent_png = out / (scene.stem().string() + "_lucent.png");
    write_image(lucent_png.string(), mine, ImageWriteOptions{});
    ImageDiff d = compare_images(read_image(lucent_png.string()), read_image(ref.string()));
    if (!d.identical()) {
      EXPECT_GE(*d.psnr, s.min_psnr) << s.path;
    }
  }
}

}  // namespace
}  // namespace lucent
