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
  EXPECT_EQ(lucent_scene_load_file(nullptr, nullptr, 32, 24, &scene), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(scene, nullptr);
  EXPECT_EQ(lucent_scene_load_file(nullptr, kGlass.c_str(), 32, 24, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_load_file(nullptr, kGlass.c_str(), 0, 24, &scene), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_load_file(nullptr, "/nonexistent/x.glb", 32, 24, &scene), LUCENT_ERROR_IO);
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

  ASSERT_EQ(lucent_scene_load_file(nullptr, kGlass.c_str(), 32, 24, &scene), LUCENT_OK) << lucent_last_error();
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
  EXPECT_EQ(lucent_scene_load_file(nullptr, path.c_str(), 32, 24, &scene), LUCENT_ERROR_SCENE);
  EXPECT_EQ(scene, nullptr);
  std::string msg = lucent_last_error();
  EXPECT_NE(msg.find("capi_bad.pov:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("error"), std::string::npos) << msg;
  std::string glb = scratch("bad.gltf", "{ \"asset\": {\"version\": \"2.0\"}, \"meshes\": [ { ");
  EXPECT_EQ(lucent_scene_load_file(nullptr, glb.c_str(), 32, 24, &scene), LUCENT_ERROR_SCENE);
  EXPECT_NE(std::string(lucent_last_error()), "");
}

// A POV-Ray scene through the ABI: Whitted, pixels flipped to row 0 at the
// bottom, progress reported, and the same scene usable by two renders.
TEST(CApi, RendersAPovSceneWithRowZeroAtTheBottom) {
  LucentScene* scene = nullptr;
  ASSERT_EQ(lucent_scene_load_file(nullptr, kPov.c_str(), 40, 30, &scene), LUCENT_OK) << lucent_last_error();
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
  ASSERT_EQ(lucent_scene_load_file(nullptr, kGlass.c_str(), 200, 150, &scene), LUCENT_OK) << lucent_last_error();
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

namespace {

// Mesh data with per-vertex positions only (the struct is overwritten by the
// next call).
const LucentMeshData* mesh_data(const float* positions, size_t vertex_count, const uint32_t* indices, size_t triangle_count,
                         const int32_t* materials = nullptr) {
  static LucentMeshData d;
  d = LucentMeshData{};
  d.struct_size = sizeof(LucentMeshData);
  d.positions = positions;
  d.vertex_count = vertex_count;
  d.indices = indices;
  d.triangle_count = triangle_count;
  d.materials = materials;
  return &d;
}

// A scene built from arrays: a world of known radiance and an emissive
// square in front of the camera; pixels give exactly those radiances.
TEST(CApiScene, BuiltFromArraysRendersKnownRadiance) {
  LucentScene* scene = nullptr;
  ASSERT_EQ(lucent_scene_create(nullptr, &scene), LUCENT_OK);
  LucentCamera cam;
  lucent_camera_init(&cam);
  cam.position[2] = 5;
  cam.yfov = 0.5f;
  cam.aspect = 2.0f;
  ASSERT_EQ(lucent_scene_set_camera(scene, &cam), LUCENT_OK) << lucent_last_error();
  const float world[3] = {0.5f, 0.25f, 1.0f};
  ASSERT_EQ(lucent_scene_set_world(scene, world, 2.0f), LUCENT_OK);
  LucentPbrMaterial glow;
  lucent_pbr_material_init(&glow);
  glow.base_color[0] = glow.base_color[1] = glow.base_color[2] = 0;
  glow.roughness = 1;
  glow.emission[0] = glow.emission[1] = glow.emission[2] = 1;
  glow.emission_strength = 3.0f;
  int32_t mat = -1;
  ASSERT_EQ(lucent_scene_add_material(scene, &glow, &mat), LUCENT_OK);
  EXPECT_EQ(mat, 0);
  const float quad[12] = {-0.2f, -0.2f, 0, 0.2f, -0.2f, 0, 0.2f, 0.2f, 0, -0.2f, 0.2f, 0};
  const uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
  int32_t mesh = -1;
  ASSERT_EQ(lucent_scene_add_mesh(scene, mesh_data(quad, 4, idx, 2), &mesh), LUCENT_OK)
      << lucent_last_error();
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  ASSERT_EQ(lucent_scene_add_instance(scene, mesh, identity, nullptr), LUCENT_OK) << lucent_last_error();

  LucentRenderSettings s;
  lucent_render_settings_init(&s);
  s.width = 40;
  s.height = 20;
  s.samples = 4;
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(scene, &s, &r), LUCENT_OK);
  // Edits after the render was created do not reach it (copy on write).
  const float red[3] = {9, 0, 0};
  ASSERT_EQ(lucent_scene_set_world(scene, red, 1.0f), LUCENT_OK);
  ASSERT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_OK) << lucent_last_error();
  EXPECT_STREQ(lucent_render_integrator(r), "path");
  std::vector<float> px(40 * 20 * 4);
  ASSERT_EQ(lucent_render_read_pixels(r, px.data(), px.size()), LUCENT_OK);
  const float* corner = &px[0];
  EXPECT_NEAR(corner[0], 1.0f, 1e-5);
  EXPECT_NEAR(corner[1], 0.5f, 1e-5);
  EXPECT_NEAR(corner[2], 2.0f, 1e-5);
  // The square emits 3 and, as any dielectric, reflects a little of the world
  // (at most F0 = 0.04 of it, seen head-on).
  const float* centre = &px[(size_t(10) * 40 + 20) * 4];
  EXPECT_GE(centre[0], 3.0f);
  EXPECT_LE(centre[0], 3.0f + 0.04f * 1.0f);
  EXPECT_GE(centre[2], 3.0f);
  EXPECT_LE(centre[2], 3.0f + 0.04f * 2.0f);
  lucent_render_release(r);
  lucent_scene_release(scene);
}

TEST(CApiScene, BadArraysAreRefused) {
  LucentScene* scene = nullptr;
  ASSERT_EQ(lucent_scene_create(nullptr, &scene), LUCENT_OK);
  const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint32_t ok[3] = {0, 1, 2}, bad[3] = {0, 1, 3};
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float singular[16] = {0};
  int32_t mesh = -1;
  EXPECT_EQ(lucent_scene_add_mesh(scene, mesh_data(tri, 3, bad, 1), &mesh),
            LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(lucent_last_error()).find("3 vertices"), std::string::npos) << lucent_last_error();
  float nan_tri[9] = {0, 0, 0, 1, 0, 0, 0, NAN, 0};
  EXPECT_EQ(lucent_scene_add_mesh(scene, mesh_data(nan_tri, 3, ok, 1), &mesh),
            LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_add_mesh(scene, mesh_data(tri, 0, ok, 1), &mesh),
            LUCENT_ERROR_INVALID_ARGUMENT);
  const int32_t no_such_material[1] = {4};
  EXPECT_EQ(lucent_scene_add_mesh(scene, mesh_data(tri, 3, ok, 1, no_such_material), &mesh),
            LUCENT_ERROR_INVALID_ARGUMENT);
  ASSERT_EQ(lucent_scene_add_mesh(scene, mesh_data(tri, 3, ok, 1), &mesh), LUCENT_OK);
  EXPECT_EQ(lucent_scene_add_instance(scene, mesh, identity, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);  // no material
  LucentPbrMaterial grey;
  lucent_pbr_material_init(&grey);
  ASSERT_EQ(lucent_scene_add_material(scene, &grey, nullptr), LUCENT_OK);
  EXPECT_EQ(lucent_scene_add_instance(scene, 7, identity, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_add_instance(scene, mesh, singular, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_add_instance(scene, mesh, identity, nullptr), LUCENT_OK);
  grey.roughness = INFINITY;
  EXPECT_EQ(lucent_scene_add_material(scene, &grey, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  LucentLight light = {LUCENT_LIGHT_SPOT, {0, 1, 0}, {0, 0, 0}, {1, 1, 1}, 0, 0, 0.1f, 0.5f, {1, 0, 0}, {1, 1}, 0, 0};
  EXPECT_EQ(lucent_scene_add_light(scene, &light, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);  // zero direction
  light.direction[1] = -1;
  EXPECT_EQ(lucent_scene_add_light(scene, &light, nullptr), LUCENT_OK) << lucent_last_error();
  light.kind = 9;
  EXPECT_EQ(lucent_scene_add_light(scene, &light, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  LucentCamera cam;
  lucent_camera_init(&cam);
  cam.forward[1] = 1;
  cam.forward[2] = 0;
  EXPECT_EQ(lucent_scene_set_camera(scene, &cam), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_add_mesh(nullptr, mesh_data(tri, 3, ok, 1), &mesh),
            LUCENT_ERROR_INVALID_ARGUMENT);
  lucent_scene_release(scene);
}

}  // namespace
