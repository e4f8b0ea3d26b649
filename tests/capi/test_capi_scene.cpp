// The C ABI's scene verbs: stable ids through updates and removal, renders
// that show (or no longer show) what was edited, snapshots that edits do not
// reach, the device's error callback, and bad arguments for every verb.
#include <chrono>
#include <cmath>
#include <fstream>

#include "tests/capi/capi_test_util.h"

namespace {

using namespace capi_test;

// Two glowing quads: red on the left (x < 0), green on the right.
struct TwoQuads {
  LucentScene* scene = make_scene(0.0f, 2.0f);
  int32_t red = -1, green = -1, left = -1, right = -1, left_inst = -1, right_inst = -1;
  TwoQuads() {
    LucentPbrMaterial r = glow(1, 0, 0), g = glow(0, 1, 0);
    EXPECT_EQ(lucent_scene_add_material(scene, &r, &red), LUCENT_OK);
    EXPECT_EQ(lucent_scene_add_material(scene, &g, &green), LUCENT_OK);
    Quad a(0.4f, -0.6f), b(0.4f, 0.6f);
    std::vector<int32_t> ma(2, red), mb(2, green);
    LucentMeshData da = a.data(ma.data()), db = b.data(mb.data());
    EXPECT_EQ(lucent_scene_add_mesh(scene, &da, &left), LUCENT_OK) << last_error();
    EXPECT_EQ(lucent_scene_add_mesh(scene, &db, &right), LUCENT_OK) << last_error();
    EXPECT_EQ(lucent_scene_add_instance(scene, left, kIdentity, &left_inst), LUCENT_OK) << last_error();
    EXPECT_EQ(lucent_scene_add_instance(scene, right, kIdentity, &right_inst), LUCENT_OK) << last_error();
  }
  ~TwoQuads() { lucent_scene_release(scene); }
  // The centre pixels of the left and right quads (40 x 20 image).
  std::vector<float> shot() { return render(scene, settings(40, 20)); }
};

constexpr int kLeftX = 40 / 2 - 5, kRightX = 40 / 2 + 5, kMidY = 10;

TEST(CApiScene, IdsAreStableThroughUpdatesAndRemovals) {
  TwoQuads t;
  EXPECT_EQ(t.left, 0);
  EXPECT_EQ(t.right, 1);
  EXPECT_EQ(t.left_inst, 0);
  EXPECT_EQ(t.right_inst, 1);
  Quad q(0.1f);
  LucentMeshData d = q.data();
  int32_t third = -1, third_inst = -1;
  ASSERT_EQ(lucent_scene_add_mesh(t.scene, &d, &third), LUCENT_OK);
  ASSERT_EQ(lucent_scene_add_instance(t.scene, third, kIdentity, &third_inst), LUCENT_OK);
  EXPECT_EQ(third, 2);
  EXPECT_EQ(third_inst, 2);
  // Removing mesh 0 removes instance 0; ids 1 and 2 keep working.
  ASSERT_EQ(lucent_scene_remove_mesh(t.scene, t.left), LUCENT_OK);
  EXPECT_EQ(lucent_scene_set_instance_matrix(t.scene, t.left_inst, kIdentity), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("instance 0 does not exist"), std::string::npos) << last_error();
  EXPECT_EQ(lucent_scene_remove_mesh(t.scene, t.left), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_update_mesh(t.scene, t.left, &d), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_add_instance(t.scene, t.left, kIdentity, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_update_mesh(t.scene, third, &d), LUCENT_OK) << last_error();
  EXPECT_EQ(lucent_scene_set_instance_matrix(t.scene, third_inst, kIdentity), LUCENT_OK);
  EXPECT_EQ(lucent_scene_remove_instance(t.scene, t.right_inst), LUCENT_OK);
  EXPECT_EQ(lucent_scene_remove_instance(t.scene, t.right_inst), LUCENT_ERROR_INVALID_ARGUMENT);
  int32_t next = -1;
  ASSERT_EQ(lucent_scene_add_mesh(t.scene, &d, &next), LUCENT_OK);
  EXPECT_EQ(next, 3) << "ids are never reused";
  // Lights likewise.
  LucentLight l = {LUCENT_LIGHT_POINT, {0, 2, 0}, {0, -1, 0}, {1, 1, 1}, 0.1f, 0, 0, 0.5f, {1, 0, 0}, {1, 1}, 0, 0};
  int32_t l0 = -1, l1 = -1;
  ASSERT_EQ(lucent_scene_add_light(t.scene, &l, &l0), LUCENT_OK) << last_error();
  ASSERT_EQ(lucent_scene_add_light(t.scene, &l, &l1), LUCENT_OK);
  EXPECT_EQ(l1, l0 + 1);
  EXPECT_EQ(lucent_scene_remove_light(t.scene, l0), LUCENT_OK);
  EXPECT_EQ(lucent_scene_update_light(t.scene, l0, &l), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_remove_light(t.scene, l0), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_update_light(t.scene, l1, &l), LUCENT_OK);
}

TEST(CApiScene, RendersFollowEditsAndRemovals) {
  TwoQuads t;
  std::vector<float> px = t.shot();
  ASSERT_FALSE(px.empty());
  EXPECT_FLOAT_EQ(at(px, 40, kLeftX, kMidY)[0], 1.0f);
  EXPECT_FLOAT_EQ(at(px, 40, kRightX, kMidY)[1], 1.0f);
  // A new material for the left quad's material id: it turns blue.
  LucentPbrMaterial blue = glow(0, 0, 2);
  ASSERT_EQ(lucent_scene_update_material(t.scene, t.red, &blue), LUCENT_OK) << last_error();
  px = t.shot();
  EXPECT_FLOAT_EQ(at(px, 40, kLeftX, kMidY)[0], 0.0f);
  EXPECT_FLOAT_EQ(at(px, 40, kLeftX, kMidY)[2], 2.0f);
  // Moving the right quad up by 3 takes it out of the picture.
  std::vector<float> up = translation(0, 3, 0);
  ASSERT_EQ(lucent_scene_set_instance_matrix(t.scene, t.right_inst, up.data()), LUCENT_OK);
  px = t.shot();
  EXPECT_FLOAT_EQ(at(px, 40, kRightX, kMidY)[1], 0.0f);
  EXPECT_FLOAT_EQ(at(px, 40, kLeftX, kMidY)[2], 2.0f);
  // A second instance of the right mesh, in place, brings it back.
  int32_t again = -1;
  ASSERT_EQ(lucent_scene_add_instance(t.scene, t.right, kIdentity, &again), LUCENT_OK);
  px = t.shot();
  EXPECT_FLOAT_EQ(at(px, 40, kRightX, kMidY)[1], 1.0f);
  // Removing the left mesh removes its instance from the render.
  ASSERT_EQ(lucent_scene_remove_mesh(t.scene, t.left), LUCENT_OK);
  px = t.shot();
  EXPECT_FLOAT_EQ(at(px, 40, kLeftX, kMidY)[2], 0.0f);
  EXPECT_FLOAT_EQ(at(px, 40, kRightX, kMidY)[1], 1.0f);
  // Replacing the right mesh's data (a smaller quad, off centre) keeps its instances.
  Quad small(0.12f, 1.0f, 0.0f);
  LucentMeshData d = small.data();
  ASSERT_EQ(lucent_scene_update_mesh(t.scene, t.right, &d), LUCENT_OK);
  px = t.shot();
  EXPECT_FLOAT_EQ(at(px, 40, kRightX, kMidY)[1], 0.0f);
  EXPECT_FLOAT_EQ(at(px, 40, 27, kMidY)[2], 2.0f) << "the new quad uses material 0 (now blue-emitting)";
}

TEST(CApiScene, ARenderKeepsItsSnapshot) {
  TwoQuads t;
  LucentRenderSettings s = settings(40, 20);
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(t.scene, &s, &r), LUCENT_OK);
  ASSERT_EQ(lucent_scene_remove_mesh(t.scene, t.left), LUCENT_OK);
  LucentCamera away = camera_at(-5, 0.5f, 2.0f);  // behind the quads, looking away
  ASSERT_EQ(lucent_scene_set_camera(t.scene, &away), LUCENT_OK);
  ASSERT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_OK) << last_error();
  std::vector<float> px(40 * 20 * 4);
  ASSERT_EQ(lucent_render_read_pixels(r, px.data(), px.size()), LUCENT_OK);
  EXPECT_FLOAT_EQ(at(px, 40, kLeftX, kMidY)[0], 1.0f);
  lucent_render_release(r);
  px = t.shot();
  EXPECT_FLOAT_EQ(at(px, 40, kRightX, kMidY)[1], 0.0f);
}

// The viewport's case: a camera move re-renders without rebuilding the
// geometry (the built scene is kept while only the camera changes).
TEST(CApiScene, ACameraMoveDoesNotRebuildTheGeometry) {
  LucentScene* scene = make_scene(0.0f);
  LucentPbrMaterial g = glow(1, 1, 1);
  ASSERT_EQ(lucent_scene_add_material(scene, &g, nullptr), LUCENT_OK);
  // A 200k-triangle grid (316 x 316 quads) in the z = 0 plane.
  const int n = 316;
  std::vector<float> pos;
  std::vector<uint32_t> idx;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      pos.push_back(-1.0f + 2.0f * float(x) / n);
      pos.push_back(-1.0f + 2.0f * float(y) / n);
      pos.push_back(0.0f);
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      uint32_t a = uint32_t(y * (n + 1) + x), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
      idx.insert(idx.end(), {a, b, d, a, d, c});
    }
  LucentMeshData md = mesh(pos, idx);
  int32_t m = -1;
  ASSERT_EQ(lucent_scene_add_mesh(scene, &md, &m), LUCENT_OK) << last_error();
  ASSERT_EQ(lucent_scene_add_instance(scene, m, kIdentity, nullptr), LUCENT_OK);
  LucentRenderSettings s = settings(64, 64);
  auto timed = [&] {
    auto t0 = std::chrono::steady_clock::now();
    std::vector<float> px = render(scene, s);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  timed();  // first build
  double camera_times = 0, mesh_times = 0;
  for (int i = 0; i < 3; ++i) {
    LucentCamera c = camera_at(5.0f + 0.1f * float(i + 1), 0.5f, 1.0f);
    ASSERT_EQ(lucent_scene_set_camera(scene, &c), LUCENT_OK);
    camera_times += timed();
    ASSERT_EQ(lucent_scene_update_mesh(scene, m, &md), LUCENT_OK);
    mesh_times += timed();
  }
  std::printf("new render of a 200k-triangle mesh at 64x64, 1 spp: after a camera change %.1f ms, "
              "after a mesh change %.1f ms\n", camera_times / 3 * 1e3, mesh_times / 3 * 1e3);
  EXPECT_LT(camera_times, 0.5 * mesh_times);
  lucent_scene_release(scene);
}

TEST(CApiScene, TheErrorCallbackGetsEveryFailure) {
  struct Log {
    int calls = 0;
    LucentStatus status = LUCENT_OK;
    std::string message;
  } log;
  LucentDevice* dev = nullptr;
  ASSERT_EQ(lucent_device_create(2, &dev), LUCENT_OK);
  ASSERT_EQ(lucent_device_set_error_callback(
                dev,
                [](void* u, LucentStatus st, const char* msg) {
                  auto* l = static_cast<Log*>(u);
                  ++l->calls;
                  l->status = st;
                  l->message = msg;
                },
                &log),
            LUCENT_OK);
  LucentScene* scene = make_scene(0.0f, 1.0f, dev);
  lucent_device_release(dev);  // the scene keeps the device alive
  EXPECT_EQ(log.calls, 0);
  EXPECT_EQ(lucent_scene_remove_mesh(scene, 5), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(log.calls, 1);
  EXPECT_EQ(log.status, LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(log.message, last_error());
  EXPECT_NE(log.message.find("mesh 5"), std::string::npos) << log.message;
  int32_t t = -1;
  EXPECT_EQ(lucent_scene_add_texture_file(scene, "/nonexistent/tex.png", 0, &t), LUCENT_ERROR_IO);
  EXPECT_EQ(log.calls, 2);
  EXPECT_EQ(log.status, LUCENT_ERROR_IO);
  LucentRenderSettings s = settings(8, 8);
  s.samples = 0;
  LucentRender* r = nullptr;
  EXPECT_EQ(lucent_render_create(scene, &s, &r), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(log.calls, 3);
  // A render's failure too.
  s = settings(8, 8);
  ASSERT_EQ(lucent_render_create(scene, &s, &r), LUCENT_OK);
  EXPECT_EQ(lucent_render_read_pixels(r, nullptr, 0), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(log.calls, 4);
  const float ok[3] = {1, 1, 1};
  EXPECT_EQ(lucent_scene_set_world(scene, ok, 1.0f), LUCENT_OK);
  EXPECT_EQ(log.calls, 4) << "a successful call does not call back";
  lucent_render_release(r);
  lucent_scene_release(scene);
}

TEST(CApiScene, BadArgumentsForEveryVerb) {
  constexpr LucentStatus kBad = LUCENT_ERROR_INVALID_ARGUMENT;
  Quad q(0.5f);
  LucentMeshData d = q.data();
  LucentPbrMaterial pbr;
  lucent_pbr_material_init(&pbr);
  LucentPovMaterial pov;
  lucent_pov_material_init(&pov);
  LucentCamera cam;
  lucent_camera_init(&cam);
  LucentLight l = {LUCENT_LIGHT_POINT, {0, 2, 0}, {0, -1, 0}, {1, 1, 1}, 0.1f, 0, 0, 0.5f, {1, 0, 0}, {1, 1}, 0, 0};
  const float c3[3] = {1, 1, 1}, px[4] = {1, 1, 1, 1};
  int32_t id = -1;
  // Null scene.
  EXPECT_EQ(lucent_scene_set_camera(nullptr, &cam), kBad);
  EXPECT_EQ(lucent_scene_add_texture_file(nullptr, "x.png", 0, &id), kBad);
  EXPECT_EQ(lucent_scene_add_texture_pixels(nullptr, px, 1, 1, 4, 0, &id), kBad);
  EXPECT_EQ(lucent_scene_add_material(nullptr, &pbr, &id), kBad);
  EXPECT_EQ(lucent_scene_add_pov_material(nullptr, &pov, &id), kBad);
  EXPECT_EQ(lucent_scene_update_material(nullptr, 0, &pbr), kBad);
  EXPECT_EQ(lucent_scene_add_mesh(nullptr, &d, &id), kBad);
  EXPECT_EQ(lucent_scene_update_mesh(nullptr, 0, &d), kBad);
  EXPECT_EQ(lucent_scene_remove_mesh(nullptr, 0), kBad);
  EXPECT_EQ(lucent_scene_add_instance(nullptr, 0, kIdentity, &id), kBad);
  EXPECT_EQ(lucent_scene_set_instance_matrix(nullptr, 0, kIdentity), kBad);
  EXPECT_EQ(lucent_scene_remove_instance(nullptr, 0), kBad);
  EXPECT_EQ(lucent_scene_add_light(nullptr, &l, &id), kBad);
  EXPECT_EQ(lucent_scene_update_light(nullptr, 0, &l), kBad);
  EXPECT_EQ(lucent_scene_remove_light(nullptr, 0), kBad);
  EXPECT_EQ(lucent_scene_set_world(nullptr, c3, 1), kBad);
  EXPECT_EQ(lucent_scene_set_world_texture(nullptr, 0, 1, nullptr), kBad);
  EXPECT_EQ(lucent_scene_create(nullptr, nullptr), kBad);
  EXPECT_EQ(lucent_device_create(0, nullptr), kBad);
  LucentDevice* dev = nullptr;
  EXPECT_EQ(lucent_device_create(-1, &dev), kBad);
  EXPECT_EQ(dev, nullptr);
  EXPECT_EQ(lucent_device_set_error_callback(nullptr, nullptr, nullptr), kBad);
  EXPECT_EQ(lucent_camera_init(nullptr), kBad);
  EXPECT_EQ(lucent_pbr_material_init(nullptr), kBad);
  EXPECT_EQ(lucent_pov_material_init(nullptr), kBad);
  EXPECT_EQ(lucent_camera_defaults(nullptr, sizeof(LucentCamera)), kBad);
  EXPECT_EQ(lucent_pbr_material_defaults(nullptr, sizeof(LucentPbrMaterial)), kBad);
  EXPECT_EQ(lucent_pov_material_defaults(nullptr, sizeof(LucentPovMaterial)), kBad);
  lucent_device_release(nullptr);

  LucentScene* s = make_scene();
  // Null arguments.
  EXPECT_EQ(lucent_scene_set_camera(s, nullptr), kBad);
  EXPECT_EQ(lucent_scene_add_material(s, nullptr, &id), kBad);
  EXPECT_EQ(lucent_scene_add_pov_material(s, nullptr, &id), kBad);
  EXPECT_EQ(lucent_scene_add_mesh(s, nullptr, &id), kBad);
  EXPECT_EQ(lucent_scene_add_light(s, nullptr, &id), kBad);
  EXPECT_EQ(lucent_scene_set_world(s, nullptr, 1), kBad);
  EXPECT_EQ(lucent_scene_add_texture_file(s, nullptr, 0, &id), kBad);
  EXPECT_EQ(lucent_scene_add_texture_pixels(s, nullptr, 1, 1, 4, 0, &id), kBad);
  EXPECT_EQ(lucent_scene_add_texture_pixels(s, px, 1, 1, 4, 0, nullptr), kBad);
  // Ids out of range.
  EXPECT_EQ(lucent_scene_update_material(s, 0, &pbr), kBad);
  EXPECT_EQ(lucent_scene_update_mesh(s, 0, &d), kBad);
  EXPECT_EQ(lucent_scene_add_instance(s, -1, kIdentity, &id), kBad);
  EXPECT_EQ(lucent_scene_update_light(s, 0, &l), kBad);
  EXPECT_EQ(lucent_scene_set_world_texture(s, 0, 1, nullptr), kBad);
  ASSERT_EQ(lucent_scene_add_material(s, &pbr, &id), LUCENT_OK);
  ASSERT_EQ(lucent_scene_add_mesh(s, &d, &id), LUCENT_OK);
  // NaN, Inf and out-of-range values.
  for (auto bad : {+[](LucentPbrMaterial& m) { m.roughness = NAN; }, +[](LucentPbrMaterial& m) { m.base_color[2] = INFINITY; },
                   +[](LucentPbrMaterial& m) { m.emission_strength = -1; }, +[](LucentPbrMaterial& m) { m.alpha_mode = 3; },
                   +[](LucentPbrMaterial& m) { m.base_color_texture = 0; }, +[](LucentPbrMaterial& m) { m.struct_size = 0; },
                   +[](LucentPbrMaterial& m) { m.ior = 0; }, +[](LucentPbrMaterial& m) { m.specular = -0.5f; }}) {
    LucentPbrMaterial m = pbr;
    bad(m);
    EXPECT_EQ(lucent_scene_add_material(s, &m, &id), kBad);
    EXPECT_EQ(lucent_scene_update_material(s, 0, &m), kBad);
  }
  for (auto bad : {+[](LucentPovMaterial& m) { m.phong = NAN; }, +[](LucentPovMaterial& m) { m.ior = -1; },
                   +[](LucentPovMaterial& m) { m.struct_size = 3; }}) {
    LucentPovMaterial m = pov;
    bad(m);
    EXPECT_EQ(lucent_scene_add_pov_material(s, &m, &id), kBad);
  }
  for (auto bad : {+[](LucentLight& x) { x.kind = 5; }, +[](LucentLight& x) { x.position[0] = NAN; },
                   +[](LucentLight& x) { x.intensity[1] = -1; }, +[](LucentLight& x) { x.radius = INFINITY; },
                   +[](LucentLight& x) { x.kind = LUCENT_LIGHT_SPOT, x.direction[1] = 0; },
                   +[](LucentLight& x) { x.kind = LUCENT_LIGHT_RECTANGLE, x.size[0] = 0; },
                   +[](LucentLight& x) { x.kind = LUCENT_LIGHT_DISK, x.axis_u[0] = 0, x.axis_u[1] = 1; },
                   +[](LucentLight& x) { x.spot_falloff = 2; }, +[](LucentLight& x) { x.spot_falloff = -1; }}) {
    LucentLight x = l;
    bad(x);
    EXPECT_EQ(lucent_scene_add_light(s, &x, &id), kBad);
  }
  float nan_m[16];
  std::copy(kIdentity, kIdentity + 16, nan_m);
  nan_m[13] = NAN;
  const float zero[16] = {0};
  EXPECT_EQ(lucent_scene_add_instance(s, 0, nan_m, &id), kBad);
  EXPECT_NE(last_error().find("matrix[13]"), std::string::npos) << last_error();
  EXPECT_EQ(lucent_scene_add_instance(s, 0, zero, &id), kBad);
  EXPECT_EQ(lucent_scene_add_instance(s, 0, nullptr, &id), kBad);
  const float nan3[3] = {1, NAN, 1}, neg3[3] = {1, -1, 1};
  EXPECT_EQ(lucent_scene_set_world(s, nan3, 1), kBad);
  EXPECT_EQ(lucent_scene_set_world(s, neg3, 1), kBad);
  EXPECT_EQ(lucent_scene_set_world(s, c3, INFINITY), kBad);
  float bad_px[4] = {1, NAN, 1, 1};
  EXPECT_EQ(lucent_scene_add_texture_pixels(s, bad_px, 1, 1, 4, 0, &id), kBad);
  EXPECT_NE(last_error().find("pixels[1]"), std::string::npos) << last_error();
  EXPECT_EQ(lucent_scene_add_texture_pixels(s, px, 0, 1, 4, 0, &id), kBad);
  EXPECT_EQ(lucent_scene_add_texture_pixels(s, px, 1, 1, 5, 0, &id), kBad);
  ASSERT_EQ(lucent_scene_add_texture_pixels(s, px, 1, 1, 4, 1, &id), LUCENT_OK);
  EXPECT_EQ(lucent_scene_set_world_texture(s, id, NAN, nullptr), kBad);
  const float nan9[9] = {1, 0, 0, 0, NAN, 0, 0, 0, 1}, sing9[9] = {0};
  EXPECT_EQ(lucent_scene_set_world_texture(s, id, 1, nan9), kBad);
  EXPECT_EQ(lucent_scene_set_world_texture(s, id, 1, sing9), kBad);
  EXPECT_EQ(lucent_scene_set_world_texture(s, id, 1, nullptr), LUCENT_OK) << last_error();
  // The render verbs.
  LucentRenderSettings st = settings(8, 8);
  LucentRender* r = reinterpret_cast<LucentRender*>(1);
  EXPECT_EQ(lucent_render_create(s, nullptr, &r), kBad);
  EXPECT_EQ(r, nullptr);
  EXPECT_EQ(lucent_render_create(s, &st, nullptr), kBad);
  EXPECT_EQ(lucent_render_set_pass_callback(nullptr, nullptr, nullptr), kBad);
  EXPECT_EQ(lucent_render_poll(nullptr, nullptr, nullptr, nullptr), kBad);
  EXPECT_EQ(lucent_render_read_pass(nullptr, 0, nullptr, 0), kBad);
  EXPECT_STREQ(lucent_render_integrator(nullptr), "");
  for (auto bad : {+[](LucentRenderSettings& x) { x.height = 70000; }, +[](LucentRenderSettings& x) { x.threads = -2; },
                   +[](LucentRenderSettings& x) { x.clamp_indirect = INFINITY; },
                   +[](LucentRenderSettings& x) { x.max_bounces = 2000; }, +[](LucentRenderSettings& x) { x.passes = 16; }}) {
    LucentRenderSettings b = st;
    bad(b);
    EXPECT_EQ(lucent_render_create(s, &b, &r), kBad);
    EXPECT_EQ(r, nullptr);
  }
  ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
  EXPECT_STREQ(lucent_render_integrator(r), "") << "before a run";
  std::vector<float> out(8 * 8 * 4);
  EXPECT_EQ(lucent_render_read_pixels(r, out.data(), out.size()), LUCENT_OK);
  EXPECT_EQ(out[0], 0.0f) << "zeros before the first pass";
  EXPECT_EQ(lucent_render_read_pixels(r, out.data(), 0), kBad);
  lucent_render_release(r);
  lucent_scene_release(s);
  lucent_scene_release(nullptr);
  // Loading: a device is optional, a bad extension is refused.
  LucentScene* loaded = reinterpret_cast<LucentScene*>(1);
  std::string txt = std::string(LUCENT_BINARY_DIR) + "/capi_scene.txt";
  std::ofstream(txt) << "hello";
  EXPECT_EQ(lucent_scene_load_file(nullptr, txt.c_str(), 8, 8, &loaded), kBad);
  EXPECT_EQ(loaded, nullptr);
  EXPECT_NE(last_error().find("not a .pov"), std::string::npos) << last_error();
}

}  // namespace
