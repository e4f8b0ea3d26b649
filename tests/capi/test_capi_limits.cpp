// The C ABI's limits: lucent_device_set_memory_limit stops a scene too big
// for its budget with LUCENT_ERROR_OUT_OF_MEMORY and a message, at whichever
// step would cross it (adding the mesh, building it, Embree's BVH), and the
// same scene renders under a larger budget; NaN and infinity in camera,
// material and light structs are refused naming the field.
#include <algorithm>
#include <cmath>
#include <limits>

#include "tests/capi/capi_test_util.h"

namespace {

using namespace capi_test;

struct Device {
  LucentDevice* d = nullptr;
  Device() { EXPECT_EQ(lucent_device_create(2, &d), LUCENT_OK); }
  ~Device() { lucent_device_release(d); }
};

// Adds a 300 x 300 grid (90,601 vertices, 180,000 triangles: about 4.3 MiB
// as a mesh) and renders it; returns the first failing status.
LucentStatus add_and_render(LucentDevice* device, std::string* message) {
  LucentScene* s = make_scene(0.5f, 1.0f, device);
  LucentPbrMaterial m;
  lucent_pbr_material_init(&m);
  int32_t mat = -1, mesh = -1, inst = -1;
  EXPECT_EQ(lucent_scene_add_material(s, &m, &mat), LUCENT_OK);
  Grid g(300);
  LucentMeshData data = g.data();
  LucentStatus st = lucent_scene_add_mesh(s, &data, &mesh);
  if (st == LUCENT_OK) st = lucent_scene_add_instance(s, mesh, kIdentity, &inst);
  LucentRender* r = nullptr;
  LucentRenderSettings rs = settings(8, 8);
  if (st == LUCENT_OK) st = lucent_render_create(s, &rs, &r);
  if (st == LUCENT_OK) st = lucent_render_run(r, nullptr, nullptr);
  *message = st == LUCENT_OK ? "" : lucent_last_error();
  lucent_render_release(r);
  lucent_scene_release(s);
  return st;
}

TEST(CapiLimits, MemoryLimitRefusesAMeshThatDoesNotFit) {
  Device dev;
  ASSERT_EQ(lucent_device_set_memory_limit(dev.d, 1 << 20), LUCENT_OK);
  std::string msg;
  EXPECT_EQ(add_and_render(dev.d, &msg), LUCENT_ERROR_OUT_OF_MEMORY);
  EXPECT_NE(msg.find("a mesh of 90601 vertices and 180000 triangles"), std::string::npos) << msg;
  EXPECT_NE(msg.find("more than the memory budget of 1.0 MiB (lucent_device_set_memory_limit)"),
            std::string::npos)
      << msg;
}

TEST(CapiLimits, MemoryLimitCoversTheBuild) {
  // The mesh (4.3 MiB) and the snapshot's copy fit in 12 MiB; the built
  // scene's copy and Embree's buffers do not.
  Device dev;
  ASSERT_EQ(lucent_device_set_memory_limit(dev.d, 12 << 20), LUCENT_OK);
  std::string msg;
  EXPECT_EQ(add_and_render(dev.d, &msg), LUCENT_ERROR_OUT_OF_MEMORY);
  EXPECT_NE(msg.find("more than the memory budget of 12.0 MiB"), std::string::npos) << msg;
}

TEST(CapiLimits, MemoryLimitCoversEmbreesBvh) {
  // Everything but Embree's BVH fits in 17 MiB: Embree's allocation is refused
  // by its memory monitor, and the build fails cleanly with the budget's message.
  Device dev;
  ASSERT_EQ(lucent_device_set_memory_limit(dev.d, 17 << 20), LUCENT_OK);
  std::string msg;
  EXPECT_EQ(add_and_render(dev.d, &msg), LUCENT_ERROR_OUT_OF_MEMORY);
  EXPECT_NE(msg.find("(Embree's BVH), more than the memory budget of 17.0 MiB"), std::string::npos) << msg;
}

TEST(CapiLimits, TheSameSceneRendersUnderALargerLimit) {
  Device dev;
  ASSERT_EQ(lucent_device_set_memory_limit(dev.d, uint64_t(1) << 30), LUCENT_OK);
  std::string msg;
  EXPECT_EQ(add_and_render(dev.d, &msg), LUCENT_OK) << msg;
  ASSERT_EQ(lucent_device_set_memory_limit(dev.d, 0), LUCENT_OK);  // the default (3/4 of RAM)
  EXPECT_EQ(add_and_render(dev.d, &msg), LUCENT_OK) << msg;
  EXPECT_EQ(lucent_device_set_memory_limit(nullptr, 1), LUCENT_ERROR_INVALID_ARGUMENT);
}

TEST(CapiLimits, TextureLargerThanTheLimitIsRefusedBeforeCopying) {
  Device dev;
  ASSERT_EQ(lucent_device_set_memory_limit(dev.d, 1 << 20), LUCENT_OK);
  LucentScene* s = make_scene(0.0f, 1.0f, dev.d);
  std::vector<float> px(size_t(1024) * 1024 * 4, 0.5f);  // 16 MiB as floats
  int32_t tex = -1;
  EXPECT_EQ(lucent_scene_add_texture_pixels(s, px.data(), 1024, 1024, 4, 1, &tex), LUCENT_ERROR_OUT_OF_MEMORY);
  EXPECT_NE(last_error().find("a 1024x1024 texture"), std::string::npos) << last_error();
  EXPECT_EQ(lucent_scene_add_texture_pixels(s, px.data(), 64, 64, 4, 1, &tex), LUCENT_OK) << last_error();
  lucent_scene_release(s);
}

TEST(CapiLimits, NotFiniteStructFieldsAreNamed) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  LucentScene* s = make_scene();
  LucentCamera c = camera_at(5, 0.5f, 1.0f);
  c.forward[1] = nan;
  EXPECT_EQ(lucent_scene_set_camera(s, &c), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("camera.forward[1] is not finite (NaN)"), std::string::npos) << last_error();
  LucentPbrMaterial m;
  lucent_pbr_material_init(&m);
  m.roughness = inf;
  int32_t idx = -1;
  EXPECT_EQ(lucent_scene_add_material(s, &m, &idx), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("material.roughness is not finite (infinite)"), std::string::npos) << last_error();
  LucentPovMaterial pm;
  lucent_pov_material_init(&pm);
  pm.color[2] = nan;
  EXPECT_EQ(lucent_scene_add_pov_material(s, &pm, &idx), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("material.color[2] is not finite"), std::string::npos) << last_error();
  LucentLight l{};
  l.intensity[0] = l.intensity[1] = l.intensity[2] = 1.0f;
  l.direction[2] = -1.0f;
  l.position[0] = inf;
  EXPECT_EQ(lucent_scene_add_light(s, &l, &idx), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("light.position[0] is not finite (infinite)"), std::string::npos) << last_error();
  Quad q(1.0f);
  LucentMeshData d = q.data();
  int32_t mesh = -1;
  ASSERT_EQ(lucent_scene_add_mesh(s, &d, &mesh), LUCENT_OK) << last_error();
  float matrix[16];
  std::copy(kIdentity, kIdentity + 16, matrix);
  matrix[13] = nan;
  EXPECT_EQ(lucent_scene_add_instance(s, mesh, matrix, &idx), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("matrix[13] is not finite"), std::string::npos) << last_error();
  lucent_scene_release(s);
}

}  // namespace
