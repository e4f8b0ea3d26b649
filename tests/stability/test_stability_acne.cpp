// Stability suite, self-intersection and acne (issue 6, "where methods
// fail"): one SDL scene (tests/stability/scenes/acne.pov: spheres on a
// checkered plane, a box, a torus, shadows, a mirror and glass) rendered as
// is, scaled by 1e-4 and by 1e4, and translated 1e5 from the origin, with
// camera, lights, objects and textures all transformed alike. A renderer with
// a fixed self-intersection epsilon gets acne (spawned rays hitting their own
// surface) at small scales and loses shadows or reflections at large ones.
// Figure: pixels that differ from the unscaled render by more than 4 8-bit
// levels, out of w*h, on Lucent and on POV-Ray (each against its own
// unscaled render). tests/render/test_scale_invariance.cpp does the same for
// the C++ demo scene.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "tests/stability/sdl_cases.h"

namespace lucent {
namespace {

constexpr int kWidth = 160, kHeight = 120;
constexpr int kLevels = 4;  // "more than a few 8-bit levels"

struct Placement {
  const char* id;
  double scale;
  double offset;
  // The measured figure: 0, except 3 pixels at 1e5 from the origin, all inside
  // the glass sphere, where rays refracted twice reach the checkered plane
  // near the horizon and a double's spacing there (1.5e-11) moves them
  // (reference/stability_known_differences.md; 0 at 1e3 and 1e4, 14 at 1e6).
  long lucent_bound;
};

const Image& base_render(bool povray) {
  static std::map<bool, Image> cache;
  auto it = cache.find(povray);
  if (it != cache.end()) return it->second;
  std::string sdl = stability::placed(stability::scene_text("acne"), 1.0, 0.0);
  Image img;
  if (povray) {
    auto p = stability::render_povray(sdl, "acne_base", kWidth, kHeight);
    if (p) img = *p;
  } else {
    img = stability::render_lucent(sdl, "acne_base", kWidth, kHeight);
  }
  return cache.emplace(povray, img).first->second;
}

class StabilityAcne : public ::testing::TestWithParam<Placement> {};

TEST_P(StabilityAcne, ScaledOrMovedSceneRendersLikeTheOriginal) {
  const Placement& pl = GetParam();
  std::string sdl = stability::placed(stability::scene_text("acne"), pl.scale, pl.offset);
  std::string tag = std::string("acne_") + pl.id;
  Image lucent = stability::render_lucent(sdl, tag, kWidth, kHeight);
  long lucent_bad = stability::count_differing(base_render(false), lucent, kLevels);
  std::optional<double> povray_bad;
  if (auto pov = stability::render_povray(sdl, tag, kWidth, kHeight); pov && !base_render(true).empty())
    povray_bad = double(stability::count_differing(base_render(true), *pov, kLevels));
  std::printf("FIGURE acne %s: Lucent %ld, POV-Ray %s of %d pixels differ by > %d levels\n", pl.id,
              lucent_bad, povray_bad ? std::to_string(long(*povray_bad)).c_str() : "(not run)",
              kWidth * kHeight, kLevels);
  EXPECT_LE(lucent_bad, pl.lucent_bound) << pl.id;
  stability::record_figure(
      {tag, "self-intersection",
       std::string("SDL scene (spheres, box, torus on a plane; mirror, glass, shadows) ") + pl.id,
       "pixels differing from the unscaled render (> 4 levels)", "pixels", double(lucent_bad),
       povray_bad, double(pl.lucent_bound), double(kWidth * kHeight),
       "each renderer against its own unscaled render; 160x120, no antialiasing"});
}

INSTANTIATE_TEST_SUITE_P(Placements, StabilityAcne,
                         ::testing::Values(Placement{"scaled_1e-4", 1e-4, 0.0, 0},
                                           Placement{"scaled_1e4", 1e4, 0.0, 0},
                                           Placement{"translated_1e5", 1.0, 1e5, 3}),
                         [](const auto& info) {
                           std::string s = info.param.id;
                           for (char& c : s)
                             if (c == '-') c = 'm';
                           return s;
                         });

}  // namespace
}  // namespace lucent
