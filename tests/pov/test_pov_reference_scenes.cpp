// Acceptance test of the SDL importer: every hand-written reference .pov
// scene parses, and its render equals the render of its C++ twin
// (checker_mirror_dN is checker_mirror.pov with Depth=N declared). Also
// checks that every reference/scenes/*.pov file has a twin to compare with.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/image/image.h"
#include "core/image/image_metrics.h"
#include "core/render/renderer.h"
#include "importers/pov/pov_importer.h"
#include "reference/builtin_scenes.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(LUCENT_SOURCE_DIR) / "reference" / "scenes";

Image render(const SceneDesc& desc) {
  RenderSettings s;
  s.width = 160;
  s.height = 120;
  s.threads = 2;
  Film film = render_scene(desc, s);
  return Image::from_interleaved(film.width(), film.height(), 4,
                                 reinterpret_cast<const float*>(film.pixels().data()));
}

struct Case {
  std::string builtin, pov;
  PovOptions opts;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const BuiltinScene& b : builtin_scenes()) {
    if (!b.has_pov_twin) continue;
    Case c{b.name, b.name, {}};
    if (b.name.rfind("checker_mirror_d", 0) == 0) {
      c.pov = "checker_mirror";
      c.opts.declares = {{"Depth", b.name.substr(16)}};
    }
    out.push_back(c);
  }
  return out;
}

TEST(PovReferenceScenes, EveryPovFileHasATwin) {
  std::set<std::string> twins;
  for (const Case& c : cases()) twins.insert(c.pov);
  int files = 0;
  for (const auto& e : fs::directory_iterator(kScenes)) {
    if (e.path().extension() != ".pov") continue;
    ++files;
    EXPECT_TRUE(twins.count(e.path().stem().string())) << e.path() << " has no C++ twin";
  }
  EXPECT_GE(files, 8);
}

TEST(PovReferenceScenes, RendersMatchTheTwins) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.builtin);
    fs::path file = kScenes / (c.pov + ".pov");
    ASSERT_TRUE(fs::exists(file)) << file;
    std::vector<PovWarning> warnings;
    PovOptions opts = c.opts;
    opts.warning_sink = [&](const PovWarning& w) { warnings.push_back(w); };
    SceneDesc parsed;
    try {
      parsed = load_pov_scene(file.string(), opts);
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    for (const PovWarning& w : warnings) ADD_FAILURE() << w.loc.str() << ": " << w.message;
    const BuiltinScene* twin = find_builtin_scene(c.builtin);
    ASSERT_NE(twin, nullptr);
    SceneDesc built = twin->build();
    EXPECT_EQ(parsed.objects.size(), built.objects.size());
    EXPECT_EQ(parsed.lights.size(), built.lights.size());
    EXPECT_EQ(parsed.globals.max_trace_level, built.globals.max_trace_level);
    ImageDiff d = compare_images(render(parsed), render(built));
    if (!d.identical()) {
      EXPECT_GE(*d.psnr, 60.0) << c.builtin << " differs from its twin";
    }
  }
}

}  // namespace
}  // namespace lucent
