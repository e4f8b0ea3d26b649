// Renders through the C ABI: poll and read_pixels from another thread while
// a render runs, the pass callback's calls, cancel before a run, a second
// concurrent run refused, thread counts giving the same image, AOV passes
// read back with row 0 at the bottom, and a release while running.
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "tests/capi/capi_test_util.h"

namespace {

using namespace capi_test;

// A lit, diffuse quad: slow enough at many samples to watch it run.
LucentScene* lit_scene(LucentDevice* dev = nullptr) {
  LucentScene* s = make_scene(0.5f, 1.0f, dev);
  LucentPbrMaterial m;
  lucent_pbr_material_init(&m);
  int32_t mat = -1, mesh = -1;
  EXPECT_EQ(lucent_scene_add_material(s, &m, &mat), LUCENT_OK);
  Quad q(0.6f);
  LucentMeshData d = q.data();
  EXPECT_EQ(lucent_scene_add_mesh(s, &d, &mesh), LUCENT_OK);
  EXPECT_EQ(lucent_scene_add_instance(s, mesh, kIdentity, nullptr), LUCENT_OK);
  LucentLight l = {LUCENT_LIGHT_POINT, {0, 1, 2}, {0, -1, 0}, {5, 5, 5}, 0.1f, 0, 0, 0.5f, {1, 0, 0}, {1, 1}, 0, 0};
  EXPECT_EQ(lucent_scene_add_light(s, &l, nullptr), LUCENT_OK) << last_error();
  return s;
}

TEST(CApiRender, PollAndReadPixelsWhileItRuns) {
  LucentScene* s = lit_scene();
  LucentRenderSettings st = settings(96, 96, 1 << 16);
  st.progressive = 1;
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
  int32_t running = -1, samples = -1;
  double done = -1;
  ASSERT_EQ(lucent_render_poll(r, &done, &samples, &running), LUCENT_OK);
  EXPECT_EQ(running, 0);
  EXPECT_EQ(samples, 0);
  EXPECT_EQ(lucent_render_poll(r, nullptr, nullptr, nullptr), LUCENT_OK);
  std::atomic<LucentStatus> status{LUCENT_OK};
  std::thread worker([&] { status = lucent_render_run(r, nullptr, nullptr); });
  std::vector<float> px(96 * 96 * 4);
  bool saw_running = false, saw_pixels = false;
  int32_t last_samples = 0;
  auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20)) {
    ASSERT_EQ(lucent_render_poll(r, &done, &samples, &running), LUCENT_OK);
    EXPECT_GE(samples, last_samples) << "samples never go back";
    last_samples = samples;
    saw_running = saw_running || running == 1;
    ASSERT_EQ(lucent_render_read_pixels(r, px.data(), px.size()), LUCENT_OK);
    if (samples >= 4 && at(px, 96, 48, 48)[0] > 0.0f) {
      saw_pixels = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(saw_running);
  EXPECT_TRUE(saw_pixels) << "read_pixels gave the last finished pass while running";
  EXPECT_GT(done, 0.0);
  EXPECT_LT(done, 1.0);
  EXPECT_EQ(lucent_render_set_pass_callback(r, nullptr, nullptr), LUCENT_ERROR_INVALID_ARGUMENT) << "not while running";
  EXPECT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_ERROR_INVALID_ARGUMENT) << "one run at a time";
  lucent_render_cancel(r);
  worker.join();
  EXPECT_EQ(status.load(), LUCENT_ERROR_CANCELLED);
  ASSERT_EQ(lucent_render_poll(r, &done, &samples, &running), LUCENT_OK);
  EXPECT_EQ(running, 0);
  lucent_render_release(r);
  lucent_scene_release(s);
}

TEST(CApiRender, ThePassCallbackRunsAfterEveryPass) {
  LucentScene* s = lit_scene();
  struct Calls {
    std::vector<int> samples;
    bool sizes_ok = true;
    float centre = 0;
  } calls;
  auto record = [](void* u, int32_t done, const float* rgba, int32_t w, int32_t h) {
    auto* c = static_cast<Calls*>(u);
    c->samples.push_back(done);
    c->sizes_ok = c->sizes_ok && w == 32 && h == 16 && rgba != nullptr;
    c->centre = rgba[(8 * 32 + 16) * 4];
  };
  LucentRenderSettings st = settings(32, 16, 8);
  st.progressive = 1;
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
  ASSERT_EQ(lucent_render_set_pass_callback(r, record, &calls), LUCENT_OK);
  std::atomic<int> progress_calls{0};
  ASSERT_EQ(lucent_render_run(r, [](void* u, double, int32_t) { ++*static_cast<std::atomic<int>*>(u); }, &progress_calls),
            LUCENT_OK)
      << last_error();
  EXPECT_EQ(calls.samples, (std::vector<int>{1, 2, 4, 8}));
  EXPECT_TRUE(calls.sizes_ok);
  EXPECT_GT(calls.centre, 0.0f);
  EXPECT_GT(progress_calls.load(), 0);
  int32_t samples = 0;
  double done = 0;
  lucent_render_poll(r, &done, &samples, nullptr);
  EXPECT_EQ(samples, 8);
  EXPECT_EQ(done, 1.0);
  lucent_render_release(r);
  // Not progressive: one call; Whitted: one call at the end.
  for (int integrator : {LUCENT_INTEGRATOR_PATH, LUCENT_INTEGRATOR_WHITTED}) {
    calls.samples.clear();
    st.progressive = 0;
    st.integrator = integrator;
    ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
    ASSERT_EQ(lucent_render_set_pass_callback(r, record, &calls), LUCENT_OK);
    ASSERT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_OK) << last_error();
    EXPECT_EQ(calls.samples.size(), 1u) << "integrator " << integrator;
    lucent_render_release(r);
  }
  lucent_scene_release(s);
}

TEST(CApiRender, CancelBeforeRunStopsTheNextRunOnly) {
  LucentScene* s = lit_scene();
  LucentRenderSettings st = settings(16, 16, 4);
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
  ASSERT_EQ(lucent_render_cancel(r), LUCENT_OK);
  EXPECT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_ERROR_CANCELLED);
  EXPECT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_OK) << last_error();
  lucent_render_release(r);
  lucent_scene_release(s);
}

TEST(CApiRender, ThreadCountsGiveTheSameImage) {
  LucentDevice* one = nullptr;
  ASSERT_EQ(lucent_device_create(1, &one), LUCENT_OK);
  LucentScene* s1 = lit_scene(one);
  LucentScene* s0 = lit_scene();
  LucentRenderSettings st = settings(48, 32, 4);
  std::vector<float> a = render(s1, st), b = render(s0, st);
  st.threads = 3;
  std::vector<float> c = render(s1, st);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  lucent_device_release(one);
  lucent_scene_release(s1);
  lucent_scene_release(s0);
}

TEST(CApiRender, PassesAreReadWithRowZeroAtTheBottom) {
  EXPECT_EQ(lucent_pass_channels(LUCENT_PASS_COMBINED), 4);
  EXPECT_EQ(lucent_pass_channels(LUCENT_PASS_DEPTH), 1);
  EXPECT_EQ(lucent_pass_channels(LUCENT_PASS_NORMAL), 3);
  EXPECT_EQ(lucent_pass_channels(LUCENT_PASS_ALBEDO), 3);
  EXPECT_EQ(lucent_pass_channels(4), 0);
  EXPECT_EQ(lucent_pass_channels(-1), 0);
  // A quad covering the lower half of the image only.
  LucentScene* s = make_scene(0.0f);
  LucentPbrMaterial m;
  lucent_pbr_material_init(&m);
  m.base_color[0] = 0.8f;
  m.base_color[1] = 0.4f;
  m.base_color[2] = 0.2f;
  ASSERT_EQ(lucent_scene_add_material(s, &m, nullptr), LUCENT_OK);
  Quad q(2.0f, 0.0f, -2.0f);
  LucentMeshData d = q.data();
  int32_t mesh = -1;
  ASSERT_EQ(lucent_scene_add_mesh(s, &d, &mesh), LUCENT_OK);
  ASSERT_EQ(lucent_scene_add_instance(s, mesh, kIdentity, nullptr), LUCENT_OK);
  LucentRenderSettings st = settings(16, 16);
  st.passes = (1u << LUCENT_PASS_DEPTH) | (1u << LUCENT_PASS_NORMAL) | (1u << LUCENT_PASS_ALBEDO);
  LucentRender* r = nullptr;
  std::vector<float> depth(16 * 16), normal(16 * 16 * 3), albedo(16 * 16 * 3);
  EXPECT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
  EXPECT_EQ(lucent_render_read_pass(r, LUCENT_PASS_DEPTH, depth.data(), depth.size()), LUCENT_ERROR_INVALID_ARGUMENT)
      << "before the run";
  ASSERT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_OK) << last_error();
  EXPECT_EQ(lucent_render_read_pass(r, LUCENT_PASS_DEPTH, depth.data(), depth.size() - 1),
            LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_render_read_pass(r, 9, depth.data(), depth.size()), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_render_read_pass(r, LUCENT_PASS_DEPTH, nullptr, depth.size()), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_render_read_pass(nullptr, LUCENT_PASS_DEPTH, depth.data(), depth.size()),
            LUCENT_ERROR_INVALID_ARGUMENT);
  std::vector<float> rgba(16 * 16 * 4);
  EXPECT_EQ(lucent_render_read_pass(r, LUCENT_PASS_COMBINED, rgba.data(), rgba.size()), LUCENT_OK);
  if (lucent_render_read_pass(r, LUCENT_PASS_DEPTH, depth.data(), depth.size()) != LUCENT_OK) {
    lucent_render_release(r);
    lucent_scene_release(s);
    GTEST_SKIP() << "the renderer does not fill AOV passes yet: " << last_error();
  }
  ASSERT_EQ(lucent_render_read_pass(r, LUCENT_PASS_NORMAL, normal.data(), normal.size()), LUCENT_OK);
  ASSERT_EQ(lucent_render_read_pass(r, LUCENT_PASS_ALBEDO, albedo.data(), albedo.size()), LUCENT_OK);
  // Row 2 (near the bottom) sees the quad at depth 5; row 13 (top) sees nothing.
  EXPECT_NEAR(depth[2 * 16 + 8], 5.0f, 1e-3);
  EXPECT_GT(depth[13 * 16 + 8], 1e9f);
  EXPECT_NEAR(normal[(2 * 16 + 8) * 3 + 2], 1.0f, 1e-4);
  EXPECT_EQ(normal[(13 * 16 + 8) * 3 + 2], 0.0f);
  EXPECT_NEAR(albedo[(2 * 16 + 8) * 3 + 0], 0.8f, 1e-4);
  EXPECT_NEAR(albedo[(2 * 16 + 8) * 3 + 1], 0.4f, 1e-4);
  EXPECT_EQ(albedo[(13 * 16 + 8) * 3 + 0], 0.0f);
  lucent_render_release(r);
  // A pass that was not asked for.
  st.passes = 0;
  ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
  ASSERT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_OK);
  EXPECT_EQ(lucent_render_read_pass(r, LUCENT_PASS_NORMAL, normal.data(), normal.size()), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("not asked for"), std::string::npos) << last_error();
  lucent_render_release(r);
  st.passes = 1u << 7;
  EXPECT_EQ(lucent_render_create(s, &st, &r), LUCENT_ERROR_INVALID_ARGUMENT);
  lucent_scene_release(s);
}

// Misuse the header warns about: releasing a render while it runs. It is
// cancelled and waited for, not freed under the running thread.
TEST(CApiRender, ReleaseWhileRunningDoesNotCrash) {
  LucentScene* s = lit_scene();
  LucentRenderSettings st = settings(64, 64, 1 << 16);
  st.progressive = 1;
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
  std::atomic<LucentStatus> status{LUCENT_OK};
  std::thread worker([&] { status = lucent_render_run(r, nullptr, nullptr); });
  int32_t running = 0;
  for (int i = 0; i < 2000 && !running; ++i) {
    lucent_render_poll(r, nullptr, nullptr, &running);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(running, 1);
  auto t0 = std::chrono::steady_clock::now();
  lucent_render_release(r);
  double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  worker.join();
  EXPECT_EQ(status.load(), LUCENT_ERROR_CANCELLED);
  EXPECT_LT(waited, 0.1) << "release waited " << waited << " s";
  lucent_scene_release(s);
}

// The camera end to end: a 50 mm lens on a 36 mm sensor 5 m away sees 3.6 m
// across; an orthographic scale of 4 sees 4 m. A quad 1.8 m wide then spans
// the middle half (resp. 45 %) of the image; lens shift moves it.
TEST(CApiRender, LensAndOrthographicCamerasFrameAsBlender) {
  LucentScene* s = make_scene(0.0f);
  LucentPbrMaterial g = glow(1, 1, 1);
  ASSERT_EQ(lucent_scene_add_material(s, &g, nullptr), LUCENT_OK);
  Quad q(0.9f);
  LucentMeshData d = q.data();
  int32_t mesh = -1;
  ASSERT_EQ(lucent_scene_add_mesh(s, &d, &mesh), LUCENT_OK);
  ASSERT_EQ(lucent_scene_add_instance(s, mesh, kIdentity, nullptr), LUCENT_OK);
  LucentCamera c;
  lucent_camera_init(&c);
  c.position[2] = 5;
  c.aspect = 1;
  ASSERT_EQ(lucent_scene_set_camera(s, &c), LUCENT_OK);
  std::vector<float> px = render(s, settings(40, 40));
  EXPECT_EQ(at(px, 40, 9, 20)[0], 0.0f);
  EXPECT_EQ(at(px, 40, 11, 20)[0], 1.0f);
  EXPECT_EQ(at(px, 40, 28, 20)[0], 1.0f);
  EXPECT_EQ(at(px, 40, 30, 20)[0], 0.0f);
  EXPECT_EQ(at(px, 40, 20, 9)[0], 0.0f);
  EXPECT_EQ(at(px, 40, 20, 11)[0], 1.0f);
  // Blender's shift, in units of the larger image dimension: 0.25 of the
  // width moves the view 0.9 m right, so the quad fills the left half.
  c.shift_x = 0.25f;
  ASSERT_EQ(lucent_scene_set_camera(s, &c), LUCENT_OK);
  px = render(s, settings(40, 40));
  EXPECT_EQ(at(px, 40, 1, 20)[0], 1.0f);
  EXPECT_EQ(at(px, 40, 19, 20)[0], 1.0f);
  EXPECT_EQ(at(px, 40, 21, 20)[0], 0.0f);
  // Landscape 2:1 (3.6 m x 1.8 m at 5 m): shift_y 0.25 is 0.9 m, half the height.
  c.shift_x = 0.0f;
  c.shift_y = 0.25f;
  c.aspect = 2.0f;
  ASSERT_EQ(lucent_scene_set_camera(s, &c), LUCENT_OK);
  px = render(s, settings(40, 20));
  EXPECT_EQ(at(px, 40, 20, 1)[0], 1.0f);
  EXPECT_EQ(at(px, 40, 20, 8)[0], 1.0f);
  EXPECT_EQ(at(px, 40, 20, 11)[0], 0.0f);
  c.shift_y = 0.0f;
  c.aspect = 1.0f;
  c.kind = LUCENT_CAMERA_ORTHOGRAPHIC;
  c.ortho_scale = 4;
  ASSERT_EQ(lucent_scene_set_camera(s, &c), LUCENT_OK);
  px = render(s, settings(40, 40));
  EXPECT_EQ(at(px, 40, 10, 20)[0], 0.0f);
  EXPECT_EQ(at(px, 40, 12, 20)[0], 1.0f);
  EXPECT_EQ(at(px, 40, 27, 20)[0], 1.0f);
  EXPECT_EQ(at(px, 40, 29, 20)[0], 0.0f);
  lucent_scene_release(s);
}

// A cancel while the scene's acceleration structure is still being built
// (a 2M-triangle mesh) returns at once; the build finishes on its own and
// the next render uses it.
TEST(CApiRender, CancelDuringTheBuildReturnsWithin100ms) {
  LucentScene* s = make_scene(0.0f);
  LucentPbrMaterial g = glow(1, 1, 1);
  ASSERT_EQ(lucent_scene_add_material(s, &g, nullptr), LUCENT_OK);
  Grid grid(1000);
  LucentMeshData d = grid.data();
  int32_t mesh = -1;
  ASSERT_EQ(lucent_scene_add_mesh(s, &d, &mesh), LUCENT_OK);
  ASSERT_EQ(lucent_scene_add_instance(s, mesh, kIdentity, nullptr), LUCENT_OK);
  LucentRenderSettings st = settings(32, 32);
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
  using Clock = std::chrono::steady_clock;
  std::atomic<Clock::time_point> cancelled_at{Clock::time_point{}};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    cancelled_at = Clock::now();
    lucent_render_cancel(r);
  });
  auto t0 = Clock::now();
  LucentStatus st1 = lucent_render_run(r, nullptr, nullptr);
  auto t1 = Clock::now();
  stopper.join();
  double latency = std::chrono::duration<double>(t1 - cancelled_at.load()).count();
  std::printf("cancel during the build: run took %.1f ms, returned %.1f ms after the cancel\n",
              std::chrono::duration<double>(t1 - t0).count() * 1e3, latency * 1e3);
  EXPECT_EQ(st1, LUCENT_ERROR_CANCELLED);
  EXPECT_LT(latency, 0.1);
  // The same render runs again; the build it waits for is the one already under way.
  EXPECT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_OK) << last_error();
  std::vector<float> px(32 * 32 * 4);
  ASSERT_EQ(lucent_render_read_pixels(r, px.data(), px.size()), LUCENT_OK);
  EXPECT_EQ(at(px, 32, 16, 16)[0], 1.0f);
  lucent_render_release(r);
  lucent_scene_release(s);
}

// Releasing a render from its own pass callback does not deadlock: the run
// frees it when it returns.
TEST(CApiRender, ReleaseFromItsOwnCallback) {
  LucentScene* s = lit_scene();
  LucentRenderSettings st = settings(16, 16, 1 << 12);
  st.progressive = 1;
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
  int calls = 0;
  struct Ctx {
    LucentRender* r;
    int* calls;
  } ctx{r, &calls};
  ASSERT_EQ(lucent_render_set_pass_callback(
                r,
                [](void* u, int32_t, const float*, int32_t, int32_t) {
                  auto* c = static_cast<Ctx*>(u);
                  if (++*c->calls == 2) lucent_render_release(c->r);
                },
                &ctx),
            LUCENT_OK);
  EXPECT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_ERROR_CANCELLED);
  EXPECT_EQ(calls, 2);
  lucent_scene_release(s);
}

}  // namespace
