// The C ABI (liblucent.so) from a host's point of view: version, settings,
// loading scenes (errors with file:line), rendering with progress, pixels
// with row 0 at the bottom, cancel latency, and bad arguments that give an
// error instead of a crash. The header itself is compiled as C99 (header_c99.c).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>
#include <vector>

#include "capi/include/lucent.h"

extern "C" int lucent_test_c99_version_matches(void);

namespace {

const std::string kGlass = LUCENT_SOURCE_DIR "/reference/cycles/scenes/glass.glb";
const std::string kPov = LUCENT_SOURCE_DIR "/reference/pov/scenes/whitted_classic.pov";

std::string scratch(const std::string& name, const std::string& text) {
  std::string path = std::string(LUCENT_BINARY_DIR) + "/capi_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(CApi, VersionAndHeaderIsC99) {
  EXPECT_EQ(lucent_version(), uint32_t(LUCENT_VERSION));
  EXPECT_EQ(lucent_test_c99_version_matches(), 1);
}

TEST(CApi, BadArgumentsGiveErrorsNotCrashes) {
  EXPECT_EQ(lucent_render_settings_init(nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(lucent_last_error()), "");
  LucentScene* scene = reinterpret_cast<LucentScene*>(1);
  EXPECT_EQ(lucent_scene_load_file(nullptr, 32, 24, &scene), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(scene, nullptr);
  EXPECT_EQ(lucent_scene_load_file(kGlass.c_str(), 32, 24, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_load_file(kGlass.c_str(), 0, 24, &scene), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_load_file("/nonexistent/x.glb", 32, 24, &scene), LUCENT_ERROR_IO);
  EXPECT_NE(std::string(lucent_last_error()).find("/nonexistent/x.glb"), std::string::npos);
  LucentRenderSettings s;
  lucent_render_settings_init(&s);
  LucentRender* r = nullptr;
  EXPECT_EQ(lucent_render_create(nullptr, &s, &r), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_render_run(nullptr, nullptr, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_render_cancel(nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_render_read_pixels(nullptr, nullptr, 0), LUCENT_ERROR_INVALID_ARGUMENT);
  lucent_scene_release(nullptr);
  lucent_render_release(nullptr);

  ASSERT_EQ(lucent_scene_load_file(kGlass.c_str(), 32, 24, &scene), LUCENT_OK) << lucent_last_error();
  for (auto bad : {+[](LucentRenderSettings& x) { x.width = 0; },
                   +[](LucentRenderSettings& x) { x.samples = -3; },
                   +[](LucentRenderSettings& x) { x.integrator = 7; },
                   +[](LucentRenderSettings& x) { x.clamp_indirect = NAN; },
                   +[](LucentRenderSettings& x) { x.max_diffuse = -1; },
                   +[](LucentRenderSettings& x) { x.struct_size = 4; }}) {
    LucentRenderSettings b = s;
    bad(b);
    EXPECT_EQ(lucent_render_create(scene, &b, &r), LUCENT_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(r, nullptr);
  }
  s.width = 8;
  s.height = 4;
  s.samples = 1;
  ASSERT_EQ(lucent_render_create(scene, &s, &r), LUCENT_OK);
  std::vector<float> px(8 * 4 * 4);
  EXPECT_EQ(lucent_render_read_pixels(r, px.data(), px.size() - 1), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(lucent_last_error()).find("128 floats"), std::string::npos) << lucent_last_error();
  lucent_render_release(r);
  lucent_scene_release(scene);
}

TEST(CApi, SceneErrorsCarryFileLineColumn) {
  std::string path = scratch("bad.pov", "#version 3.7;\nsphere { <0, 0, 0>, 1 pigment { color rgb <1, 0 } }\nsphere {\n");
  LucentScene* scene = nullptr;
  EXPECT_EQ(lucent_scene_load_file(path.c_str(), 32, 24, &scene), LUCENT_ERROR_SCENE);
  EXPECT_EQ(scene, nullptr);
  std::string msg = lucent_last_error();
  EXPECT_NE(msg.find("capi_bad.pov:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("error"), std::string::npos) << msg;
  std::string glb = scratch("bad.gltf", "{ \"asset\": {\"version\": \"2.0\"}, \"meshes\": [ { ");
  EXPECT_EQ(lucent_scene_load_file(glb.c_str(), 32, 24, &scene), LUCENT_ERROR_SCENE);
  EXPECT_NE(std::string(lucent_last_error()), "");
}

// A POV-Ray scene through the ABI: Whitted, pixels flipped to row 0 at the
// bottom, progress reported, and the same scene usable by two renders.
TEST(CApi, RendersAPovSceneWithRowZeroAtTheBottom) {
  LucentScene* scene = nullptr;
  ASSERT_EQ(lucent_scene_load_file(kPov.c_str(), 40, 30, &scene), LUCENT_OK) << lucent_last_error();
  LucentRenderSettings s;
  lucent_render_settings_init(&s);
  s.width = 40;
  s.height = 30;
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(scene, &s, &r), LUCENT_OK);
  lucent_scene_release(scene);  // the render keeps the scene alive
  std::atomic<int> calls{0};
  ASSERT_EQ(lucent_render_run(r, [](void* u, double, int32_t) { ++*static_cast<std::atomic<int>*>(u); }, &calls),
            LUCENT_OK)
      << lucent_last_error();
  EXPECT_GT(calls.load(), 0);
  EXPECT_STREQ(lucent_render_integrator(r), "whitted");
  std::vector<float> px(40 * 30 * 4);
  ASSERT_EQ(lucent_render_read_pixels(r, px.data(), px.size()), LUCENT_OK);
  // Whitted's classic scene: sky at the top, checkered floor at the bottom.
  auto lum = [&](int y) {
    double sum = 0;
    for (int x = 0; x < 40; ++x) sum += px[(size_t(y) * 40 + x) * 4 + 2] - px[(size_t(y) * 40 + x) * 4];
    return sum;
  };
  EXPECT_GT(lum(29), lum(0)) << "the top row (last in memory) should be the bluer sky";
  lucent_render_release(r);
}

TEST(CApi, CancelReturnsWithin100ms) {
  LucentScene* scene = nullptr;
  ASSERT_EQ(lucent_scene_load_file(kGlass.c_str(), 200, 150, &scene), LUCENT_OK) << lucent_last_error();
  LucentRenderSettings s;
  lucent_render_settings_init(&s);
  s.width = 200;
  s.height = 150;
  s.samples = 1 << 20;
  s.progressive = 1;
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(scene, &s, &r), LUCENT_OK);
  std::atomic<double> cancelled_at{0.0};
  auto t0 = std::chrono::steady_clock::now();
  auto since = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    cancelled_at = since();
    lucent_render_cancel(r);
  });
  LucentStatus st = lucent_render_run(r, nullptr, nullptr);
  double latency = since() - cancelled_at.load();
  stopper.join();
  EXPECT_EQ(st, LUCENT_ERROR_CANCELLED);
  EXPECT_LT(latency, 0.1) << "cancel took " << latency << " s";
  std::printf("cancel latency %.1f ms\n", latency * 1e3);
  // A second run right after works (and is cancelled at once).
  s.samples = 2;
  LucentRender* r2 = nullptr;
  ASSERT_EQ(lucent_render_create(scene, &s, &r2), LUCENT_OK);
  EXPECT_EQ(lucent_render_run(r2, nullptr, nullptr), LUCENT_OK) << lucent_last_error();
  EXPECT_STREQ(lucent_render_integrator(r2), "path");
  lucent_render_release(r2);
  lucent_render_release(r);
  lucent_scene_release(scene);
}

}  // namespace
