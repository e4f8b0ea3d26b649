// The image must not depend on the number of threads, for every sampling
// mode, and the statistics must add up.
#include <gtest/gtest.h>

#include <cstring>

#include <tbb/global_control.h>

#include "core/render/renderer.h"
#include "apps/demo_scene.h"

namespace lucent {
namespace {

Film render_with(int threads, AaSettings::Mode mode, RenderStats* stats = nullptr) {
  RenderSettings s;
  s.width = 96;
  s.height = 72;
  s.threads = threads;
  s.aa.mode = mode;
  s.aa.threshold = 0.1;
  s.aa.jitter = true;
  s.aa.spp = 4;
  s.aa.block_size = 16;
  return render_scene(make_demo_scene(), s, stats);
}

bool identical(const Film& a, const Film& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.pixels().data(), b.pixels().data(), a.pixels().size() * sizeof(glm::vec4)) == 0;
}

TEST(RenderDeterminism, SameImageForOneAndTwoThreads) {
  // The program, not the library, allows more workers than cores.
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 4);
  for (auto mode : {AaSettings::Mode::None, AaSettings::Mode::Adaptive, AaSettings::Mode::Stratified}) {
    Film one = render_with(1, mode), two = render_with(2, mode), four = render_with(4, mode);
    EXPECT_TRUE(identical(one, two)) << int(mode);
    EXPECT_TRUE(identical(one, four)) << int(mode);
  }
}

// A library must not change its host's threads: while a render runs with one
// thread, the process-wide TBB limit stays what it was (Blender's other TBB
// users keep every core). Before, the renderer held a tbb::global_control.
TEST(RenderDeterminism, RenderingLeavesTheProcessThreadLimitAlone) {
  const size_t before = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  RenderSettings s;
  s.width = 32;
  s.height = 24;
  s.threads = 1;
  std::vector<size_t> seen;
  s.progress = [&](double) {
    seen.push_back(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  };
  render_scene(make_demo_scene(), s);
  ASSERT_FALSE(seen.empty());
  for (size_t v : seen) EXPECT_EQ(v, before);
}

TEST(RenderDeterminism, StatisticsAddUp) {
  RenderStats none, adaptive;
  render_with(2, AaSettings::Mode::None, &none);
  render_with(2, AaSettings::Mode::Adaptive, &adaptive);
  EXPECT_EQ(none.camera_rays, uint64_t(96 * 72));
  EXPECT_DOUBLE_EQ(none.samples_per_pixel(), 1.0);
  EXPECT_GT(none.reflected_rays, 0u);  // the mirror sphere
  EXPECT_GT(none.refracted_rays, 0u);  // the glass sphere
  EXPECT_GT(none.shadow_rays, 0u);
  EXPECT_GT(adaptive.camera_rays, none.camera_rays);  // edges were supersampled
  EXPECT_GT(adaptive.supersampled_pixels, 0u);
  EXPECT_EQ(none.total_rays(),
            none.camera_rays + none.reflected_rays + none.refracted_rays + none.shadow_rays);
}

TEST(RenderDeterminism, FilmValuesAreFinite) {
  Film f = render_with(2, AaSettings::Mode::None);
  for (const glm::vec4& p : f.pixels())
    for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(p[c]));
}

}  // namespace
}  // namespace lucent
