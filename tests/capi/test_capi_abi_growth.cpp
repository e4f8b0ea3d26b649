// The C ABI's growing structs (lucent.h, "Growing structs") and its live-object
// counts. An older caller (a struct_size of an earlier version, 0.2's
// LucentRenderSettings without the radiosity fields) works and gets the
// defaults for what it lacks, even when the memory past its size holds values
// the library would refuse; a newer caller (struct_size past the library's)
// works when the extra bytes are zero and gets an error naming the byte when
// not; sizes below the first version, between versions or absurdly large are
// refused; the defaults functions and lucent_live_counts write only the
// caller's size. The 0.2 entry points (lucent_render_settings_init & co., now
// inline in the header) are still exported and fill only the 0.2 struct.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "tests/capi/capi_test_util.h"

namespace {

using namespace capi_test;
constexpr LucentStatus kBad = LUCENT_ERROR_INVALID_ARGUMENT;
constexpr unsigned char kPoison = 0xAB;  // as an int32: -1414812757, refused by every range check

// A POV-Ray scene with radiosity (Whitted gathers radiosity_samples rays at each first-level point).
std::string radiosity_scene() {
  std::string path = std::string(LUCENT_BINARY_DIR) + "/capi_abi_growth_radiosity.pov";
  std::ofstream(path) << "#version 3.7;\n"
                         "global_settings { assumed_gamma 1.0 radiosity { recursion_limit 1 } }\n"
                         "camera { location <0, 1.6, -4.5> look_at <0, 0.6, 0> angle 45 }\n"
                         "light_source { <-30, 50, -20> color rgb 0.9 }\n"
                         "sky_sphere { pigment { rgb <0.5, 0.6, 1.0> } }\n"
                         "plane { y, 0 pigment { rgb <0.85, 0.55, 0.25> } finish { diffuse 0.7 } }\n"
                         "sphere { <0, 0.8, 0>, 0.8 pigment { rgb 0.9 } finish { diffuse 0.8 } }\n";
  return path;
}

// Renders `scene` with the caller's settings struct as it is (struct_size included).
LucentStatus render_with(const LucentScene* scene, const void* settings, std::vector<float>* px, int w, int h) {
  LucentRender* r = nullptr;
  LucentStatus st = lucent_render_create(scene, static_cast<const LucentRenderSettings*>(settings), &r);
  if (st != LUCENT_OK) return st;
  st = lucent_render_run(r, nullptr, nullptr);
  if (px) {
    px->assign(size_t(w) * size_t(h) * 4, 0.0f);
    EXPECT_EQ(lucent_render_read_pixels(r, px->data(), px->size()), LUCENT_OK);
  }
  lucent_render_release(r);
  return st;
}

LucentLiveCounts live() {
  LucentLiveCounts c;
  lucent_live_counts_init(&c);
  EXPECT_EQ(lucent_live_counts(&c), LUCENT_OK) << lucent_last_error();
  return c;
}

TEST(CApiAbiGrowth, TheHeaderSizesAreTheStructs) {
  EXPECT_EQ(sizeof(LucentRenderSettings), LUCENT_RENDER_SETTINGS_SIZE_0_3);
  EXPECT_EQ(offsetof(LucentRenderSettings, radiosity_samples), LUCENT_RENDER_SETTINGS_SIZE_0_2);
  EXPECT_EQ(sizeof(LucentCamera), LUCENT_CAMERA_SIZE_0_2);
  EXPECT_EQ(sizeof(LucentPbrMaterial), LUCENT_PBR_MATERIAL_SIZE_0_2);
  EXPECT_EQ(sizeof(LucentPovMaterial), LUCENT_POV_MATERIAL_SIZE_0_2);
  EXPECT_EQ(sizeof(LucentMeshData), LUCENT_MESH_DATA_SIZE_0_2);
  EXPECT_EQ(sizeof(LucentLiveCounts), LUCENT_LIVE_COUNTS_SIZE_0_3);
  LucentRenderSettings s;
  ASSERT_EQ(lucent_render_settings_init(&s), LUCENT_OK);
  EXPECT_EQ(s.struct_size, sizeof s) << "the inline init passes the caller's sizeof";
  EXPECT_EQ(s.radiosity_samples, 0);
  EXPECT_EQ(s.radiosity_deeper_samples, 0);
}

TEST(CApiAbiGrowth, DefaultsWriteOnlyTheCallersSize) {
  alignas(8) unsigned char buf[sizeof(LucentRenderSettings) + 16];
  std::memset(buf, kPoison, sizeof buf);
  auto* s = reinterpret_cast<LucentRenderSettings*>(buf);
  ASSERT_EQ(lucent_render_settings_defaults(s, LUCENT_RENDER_SETTINGS_SIZE_0_2), LUCENT_OK) << lucent_last_error();
  EXPECT_EQ(s->struct_size, LUCENT_RENDER_SETTINGS_SIZE_0_2);
  EXPECT_EQ(s->width, 320);
  EXPECT_EQ(s->passes, 0u);
  for (size_t i = LUCENT_RENDER_SETTINGS_SIZE_0_2; i < sizeof buf; ++i)
    ASSERT_EQ(buf[i], kPoison) << "byte " << i << " past a 0.2 caller's struct was written";

  // A newer caller's struct: the library's fields, then zeros up to its size.
  std::memset(buf, kPoison, sizeof buf);
  ASSERT_EQ(lucent_render_settings_defaults(s, sizeof(LucentRenderSettings) + 8), LUCENT_OK) << lucent_last_error();
  EXPECT_EQ(s->struct_size, sizeof(LucentRenderSettings) + 8);
  EXPECT_EQ(s->radiosity_samples, 0);
  for (size_t i = sizeof(LucentRenderSettings); i < sizeof(LucentRenderSettings) + 8; ++i)
    ASSERT_EQ(buf[i], 0) << "byte " << i << " of a newer caller's struct is not zeroed";
  for (size_t i = sizeof(LucentRenderSettings) + 8; i < sizeof buf; ++i) ASSERT_EQ(buf[i], kPoison);

  // The same for the other structs (one version each so far).
  alignas(8) unsigned char big[256];
  std::memset(big, kPoison, sizeof big);
  ASSERT_EQ(lucent_camera_defaults(reinterpret_cast<LucentCamera*>(big), sizeof(LucentCamera) + 4), LUCENT_OK);
  EXPECT_EQ(reinterpret_cast<LucentCamera*>(big)->focal_length, 50.0f);
  for (size_t i = sizeof(LucentCamera); i < sizeof(LucentCamera) + 4; ++i) ASSERT_EQ(big[i], 0);
  ASSERT_EQ(big[sizeof(LucentCamera) + 4], kPoison);
  std::memset(big, kPoison, sizeof big);
  ASSERT_EQ(lucent_pbr_material_defaults(reinterpret_cast<LucentPbrMaterial*>(big), sizeof(LucentPbrMaterial)),
            LUCENT_OK);
  EXPECT_EQ(reinterpret_cast<LucentPbrMaterial*>(big)->alpha_texture, -1);
  ASSERT_EQ(big[sizeof(LucentPbrMaterial)], kPoison);
  std::memset(big, kPoison, sizeof big);
  ASSERT_EQ(lucent_pov_material_defaults(reinterpret_cast<LucentPovMaterial*>(big), sizeof(LucentPovMaterial)),
            LUCENT_OK);
  EXPECT_EQ(reinterpret_cast<LucentPovMaterial*>(big)->diffuse, 0.6f);
  ASSERT_EQ(big[sizeof(LucentPovMaterial)], kPoison);
}

TEST(CApiAbiGrowth, BadSizesAreClearErrors) {
  LucentRenderSettings s;
  const uint32_t v02 = LUCENT_RENDER_SETTINGS_SIZE_0_2;
  for (uint32_t bad : {0u, 4u, v02 - 4, v02 + 4, LUCENT_MAX_STRUCT_SIZE + 1, 0xFFFFFFFFu}) {
    EXPECT_EQ(lucent_render_settings_defaults(&s, bad), kBad) << bad;
    std::string m = lucent_last_error();
    EXPECT_NE(m.find("settings.struct_size is " + std::to_string(bad)), std::string::npos) << m;
  }
  EXPECT_EQ(lucent_render_settings_defaults(&s, v02 - 4), kBad);
  EXPECT_NE(last_error().find("smaller than LucentRenderSettings ever was (64 bytes in 0.2)"), std::string::npos)
      << last_error();
  EXPECT_EQ(lucent_render_settings_defaults(&s, v02 + 4), kBad);
  EXPECT_NE(last_error().find("not a size LucentRenderSettings had (64 (0.2), 72 (0.3))"), std::string::npos)
      << last_error();

  // The readers refuse the same sizes (nothing is read past a bad struct_size).
  LucentScene* scene = make_scene();
  lucent_render_settings_init(&s);
  for (uint32_t bad : {0u, v02 - 4, v02 + 4, 100000u}) {
    s.struct_size = bad;
    LucentRender* r = nullptr;
    EXPECT_EQ(lucent_render_create(scene, &s, &r), kBad) << bad;
    EXPECT_EQ(r, nullptr);
    EXPECT_NE(last_error().find("settings.struct_size is " + std::to_string(bad)), std::string::npos) << last_error();
  }
  LucentCamera c;
  lucent_camera_init(&c);
  c.struct_size = LUCENT_CAMERA_SIZE_0_2 - 4;
  EXPECT_EQ(lucent_scene_set_camera(scene, &c), kBad);
  EXPECT_NE(last_error().find("camera.struct_size is 92: smaller than LucentCamera ever was"), std::string::npos)
      << last_error();
  LucentLiveCounts counts;
  counts.struct_size = 8;
  EXPECT_EQ(lucent_live_counts(&counts), kBad);
  EXPECT_NE(last_error().find("smaller than LucentLiveCounts ever was (48 bytes in 0.3)"), std::string::npos)
      << last_error();
  lucent_scene_release(scene);
}

TEST(CApiAbiGrowth, FillingStructsKeepsTheLastError) {
  // A host may fill a struct between a failed call and reading its message.
  EXPECT_EQ(lucent_scene_set_camera(nullptr, nullptr), kBad);
  const std::string message = lucent_last_error();
  ASSERT_NE(message, "");
  LucentRenderSettings s;
  LucentCamera c;
  LucentPbrMaterial m;
  LucentPovMaterial p;
  ASSERT_EQ(lucent_render_settings_init(&s), LUCENT_OK);
  ASSERT_EQ(lucent_camera_init(&c), LUCENT_OK);
  ASSERT_EQ(lucent_pbr_material_init(&m), LUCENT_OK);
  ASSERT_EQ(lucent_pov_material_init(&p), LUCENT_OK);
  live();
  EXPECT_EQ(lucent_last_error(), message);
}

TEST(CApiAbiGrowth, AnOldCallerWorksAndGetsTheDefaults) {
  LucentScene* scene = nullptr;
  ASSERT_EQ(lucent_scene_load_file(nullptr, radiosity_scene().c_str(), 24, 18, &scene), LUCENT_OK)
      << lucent_last_error();
  const int w = 24, h = 18;
  // A 0.2 caller: its LucentRenderSettings ends where radiosity_samples starts.
  // The bytes after it are poison (an int32 of them is refused by the range
  // check), so reading past struct_size would fail the render.
  alignas(8) unsigned char old_caller[sizeof(LucentRenderSettings) + 8];
  std::memset(old_caller, kPoison, sizeof old_caller);
  auto* old_s = reinterpret_cast<LucentRenderSettings*>(old_caller);
  ASSERT_EQ(lucent_render_settings_defaults(old_s, LUCENT_RENDER_SETTINGS_SIZE_0_2), LUCENT_OK);
  old_s->width = w;
  old_s->height = h;
  old_s->integrator = LUCENT_INTEGRATOR_WHITTED;
  std::vector<float> old_px, default_px, one_ray_px;
  ASSERT_EQ(render_with(scene, old_s, &old_px, w, h), LUCENT_OK) << lucent_last_error();

  // The same bytes with a 0.3 struct_size: the poisoned fields are read, and refused.
  old_s->struct_size = LUCENT_RENDER_SETTINGS_SIZE_0_3;
  EXPECT_EQ(render_with(scene, old_s, nullptr, w, h), kBad);
  EXPECT_NE(last_error().find("radiosity_samples"), std::string::npos) << last_error();

  // A 0.3 caller at the defaults renders the old caller's image; one gather
  // ray per point (the field doing something) renders another.
  LucentRenderSettings s = settings(w, h);
  s.integrator = LUCENT_INTEGRATOR_WHITTED;
  s.samples = old_s->samples;
  ASSERT_EQ(render_with(scene, &s, &default_px, w, h), LUCENT_OK) << lucent_last_error();
  s.radiosity_samples = 1;
  ASSERT_EQ(render_with(scene, &s, &one_ray_px, w, h), LUCENT_OK) << lucent_last_error();
  EXPECT_EQ(old_px, default_px) << "the 0.2 caller did not get radiosity_samples' default";
  EXPECT_NE(one_ray_px, default_px) << "radiosity_samples changes nothing: the test proves nothing";
  lucent_scene_release(scene);
}

TEST(CApiAbiGrowth, TheExported02InitFunctionsFillOnlyThe02Struct) {
  // Callers built against 0.2 call these symbols (not inline there).
  using Init = LucentStatus (*)(void*);
  struct Legacy {
    const char* name;
    size_t size, library_size;
  } legacy[] = {{"lucent_render_settings_init", LUCENT_RENDER_SETTINGS_SIZE_0_2, sizeof(LucentRenderSettings)},
                {"lucent_camera_init", LUCENT_CAMERA_SIZE_0_2, sizeof(LucentCamera)},
                {"lucent_pbr_material_init", LUCENT_PBR_MATERIAL_SIZE_0_2, sizeof(LucentPbrMaterial)},
                {"lucent_pov_material_init", LUCENT_POV_MATERIAL_SIZE_0_2, sizeof(LucentPovMaterial)}};
  for (const Legacy& l : legacy) {
    auto fn = reinterpret_cast<Init>(dlsym(RTLD_DEFAULT, l.name));
    ASSERT_NE(fn, nullptr) << l.name << " is no longer exported";
    alignas(8) unsigned char buf[512];
    std::memset(buf, kPoison, sizeof buf);
    ASSERT_EQ(fn(buf), LUCENT_OK) << l.name << ": " << lucent_last_error();
    uint32_t size = 0;
    std::memcpy(&size, buf, 4);
    EXPECT_EQ(size, l.size) << l.name;
    for (size_t i = l.size; i < sizeof buf; ++i) ASSERT_EQ(buf[i], kPoison) << l.name << " wrote byte " << i;
    EXPECT_EQ(fn(nullptr), kBad) << l.name;
  }
}

TEST(CApiAbiGrowth, ANewerCallerWorksWhenItsExtraBytesAreZero) {
  // A caller built against a later header: each struct with 8 more bytes.
  struct NewerSettings {
    LucentRenderSettings s;
    int32_t future[2];
  } ns;
  struct NewerCamera {
    LucentCamera c;
    float future[2];
  } nc;
  struct NewerPbr {
    LucentPbrMaterial m;
    float future[2];
  } npbr;
  struct NewerPov {
    LucentPovMaterial m;
    float future[2];
  } npov;
  struct NewerMesh {
    LucentMeshData d;
    const float* future;
  } nmesh;
  std::memset(&ns, kPoison, sizeof ns);
  ASSERT_EQ(lucent_render_settings_defaults(&ns.s, sizeof ns), LUCENT_OK);
  EXPECT_EQ(ns.future[0], 0);
  EXPECT_EQ(ns.future[1], 0);
  ns.s.width = 8;
  ns.s.height = 6;
  ns.s.samples = 1;
  ASSERT_EQ(lucent_camera_defaults(&nc.c, sizeof nc), LUCENT_OK);
  nc.c.position[2] = 5;
  ASSERT_EQ(lucent_pbr_material_defaults(&npbr.m, sizeof npbr), LUCENT_OK);
  npbr.m.emission[0] = 1;
  ASSERT_EQ(lucent_pov_material_defaults(&npov.m, sizeof npov), LUCENT_OK);
  Quad quad(1.0f);
  std::memset(&nmesh, 0, sizeof nmesh);
  nmesh.d = quad.data();
  nmesh.d.struct_size = sizeof nmesh;

  LucentScene* scene = make_scene();
  int32_t id = -1, mesh = -1;
  ASSERT_EQ(lucent_scene_set_camera(scene, &nc.c), LUCENT_OK) << lucent_last_error();
  ASSERT_EQ(lucent_scene_add_material(scene, &npbr.m, &id), LUCENT_OK) << lucent_last_error();
  ASSERT_EQ(lucent_scene_add_pov_material(scene, &npov.m, &id), LUCENT_OK) << lucent_last_error();
  ASSERT_EQ(lucent_scene_update_material(scene, 0, &npbr.m), LUCENT_OK) << lucent_last_error();
  ASSERT_EQ(lucent_scene_add_mesh(scene, &nmesh.d, &mesh), LUCENT_OK) << lucent_last_error();
  ASSERT_EQ(lucent_scene_update_mesh(scene, mesh, &nmesh.d), LUCENT_OK) << lucent_last_error();
  ASSERT_EQ(lucent_scene_add_instance(scene, mesh, kIdentity, &id), LUCENT_OK) << lucent_last_error();
  std::vector<float> px;
  ASSERT_EQ(render_with(scene, &ns.s, &px, 8, 6), LUCENT_OK) << lucent_last_error();
  EXPECT_GT(at(px, 8, 4, 3)[0], 0.5f) << "the newer caller's emissive quad is not in the image";

  // A non-zero byte past the library's size asks for something it lacks.
  auto expect_refused = [](LucentStatus st, const char* what, size_t byte, size_t library_size) {
    EXPECT_EQ(st, kBad) << what;
    std::string m = lucent_last_error();
    EXPECT_NE(m.find(std::string("is a newer ") + what), std::string::npos) << m;
    EXPECT_NE(m.find("byte " + std::to_string(byte) + " not zero"), std::string::npos) << m;
    EXPECT_NE(m.find(std::to_string(library_size) + " bytes"), std::string::npos) << m;
  };
  ns.future[1] = 1;
  LucentRender* r = nullptr;
  expect_refused(lucent_render_create(scene, &ns.s, &r), "LucentRenderSettings",
                 offsetof(NewerSettings, future) + 4, sizeof(LucentRenderSettings));
  EXPECT_EQ(r, nullptr);
  nc.future[0] = 0.5f;
  expect_refused(lucent_scene_set_camera(scene, &nc.c), "LucentCamera", offsetof(NewerCamera, future) + 3,
                 sizeof(LucentCamera));
  npbr.future[1] = 2.0f;
  expect_refused(lucent_scene_add_material(scene, &npbr.m, &id), "LucentPbrMaterial",
                 offsetof(NewerPbr, future) + 7, sizeof(LucentPbrMaterial));
  expect_refused(lucent_scene_update_material(scene, 0, &npbr.m), "LucentPbrMaterial",
                 offsetof(NewerPbr, future) + 7, sizeof(LucentPbrMaterial));
  npov.future[0] = 1.0f;
  expect_refused(lucent_scene_add_pov_material(scene, &npov.m, &id), "LucentPovMaterial",
                 offsetof(NewerPov, future) + 2, sizeof(LucentPovMaterial));  // 1.0f: 00 00 80 3f
  nmesh.future = reinterpret_cast<const float*>(uintptr_t(1));
  expect_refused(lucent_scene_add_mesh(scene, &nmesh.d, &id), "LucentMeshData", offsetof(NewerMesh, future),
                 sizeof(LucentMeshData));
  expect_refused(lucent_scene_update_mesh(scene, mesh, &nmesh.d), "LucentMeshData", offsetof(NewerMesh, future),
                 sizeof(LucentMeshData));
  lucent_scene_release(scene);
}

TEST(CApiAbiGrowth, LiveCountsWriteOnlyTheCallersSize) {
  struct NewerCounts {
    LucentLiveCounts c;
    uint64_t future[2];
  } n;
  std::memset(&n, kPoison, sizeof n);
  n.c.struct_size = sizeof(LucentLiveCounts) + 8;
  ASSERT_EQ(lucent_live_counts(&n.c), LUCENT_OK) << lucent_last_error();
  EXPECT_EQ(n.c.struct_size, sizeof(LucentLiveCounts) + 8) << "struct_size is the caller's";
  EXPECT_EQ(n.c.reserved, 0u);
  EXPECT_EQ(n.future[0], 0u) << "a newer caller's field the library lacks is zeroed";
  uint64_t poison;
  std::memset(&poison, kPoison, sizeof poison);
  EXPECT_EQ(n.future[1], poison) << "written past the caller's struct_size";
  EXPECT_LT(n.c.scenes, 1000u);
}

TEST(CApiAbiGrowth, LiveCountsFollowEveryObject) {
  const LucentLiveCounts base = live();
  LucentDevice* dev = nullptr;
  ASSERT_EQ(lucent_device_create(1, &dev), LUCENT_OK);
  EXPECT_EQ(live().devices, base.devices + 1);
  LucentScene* scene = make_scene(0.5f, 1.0f, dev);
  lucent_device_release(dev);  // the scene holds the device state
  EXPECT_EQ(live().devices, base.devices + 1);
  EXPECT_EQ(live().scenes, base.scenes + 1);
  EXPECT_EQ(live().snapshots, base.snapshots) << "no snapshot before a render needs one";
  LucentRenderSettings s = settings(4, 4);
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(scene, &s, &r), LUCENT_OK) << lucent_last_error();
  EXPECT_EQ(live().renders, base.renders + 1);
  EXPECT_EQ(live().snapshots, base.snapshots + 1);
  LucentRender* r2 = nullptr;
  ASSERT_EQ(lucent_render_create(scene, &s, &r2), LUCENT_OK);
  EXPECT_EQ(live().snapshots, base.snapshots + 1) << "renders of an unedited scene share its snapshot";
  const float grey[3] = {0.2f, 0.2f, 0.2f};
  ASSERT_EQ(lucent_scene_set_world(scene, grey, 1.0f), LUCENT_OK);  // an edit: the next render makes another
  lucent_render_release(r2);
  ASSERT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_OK) << lucent_last_error();
  lucent_scene_release(scene);
  LucentLiveCounts mid = live();
  EXPECT_EQ(mid.scenes, base.scenes);
  EXPECT_EQ(mid.renders, base.renders + 1);
  EXPECT_EQ(mid.snapshots, base.snapshots + 1) << "the render keeps its snapshot after the scene is gone";
  EXPECT_EQ(mid.devices, base.devices + 1) << "the render keeps the device state";
  lucent_render_release(r);

  // Loaded scenes, exports and failed calls.
  LucentScene* loaded = nullptr;
  const std::string pov = LUCENT_SOURCE_DIR "/reference/pov/scenes/whitted_classic.pov";
  ASSERT_EQ(lucent_scene_load_file(nullptr, pov.c_str(), 16, 12, &loaded), LUCENT_OK) << lucent_last_error();
  LucentExport* exp = nullptr;
  ASSERT_EQ(lucent_scene_export(loaded, 1, &exp), LUCENT_OK) << lucent_last_error();
  EXPECT_EQ(live().exports, base.exports + 1);
  lucent_scene_release(loaded);
  EXPECT_EQ(live().exports, base.exports + 1);
  lucent_export_release(exp);
  LucentScene* none = nullptr;
  EXPECT_EQ(lucent_scene_load_file(nullptr, "/nonexistent.pov", 16, 12, &none), LUCENT_ERROR_IO);
  std::string bad = std::string(LUCENT_BINARY_DIR) + "/capi_abi_growth_bad.pov";
  std::ofstream(bad) << "#version 3.7;\nsphere { <0, 0, 0>, 1\n";
  EXPECT_EQ(lucent_scene_load_file(nullptr, bad.c_str(), 16, 12, &none), LUCENT_ERROR_SCENE);

  const LucentLiveCounts end = live();
  EXPECT_EQ(end.devices, base.devices);
  EXPECT_EQ(end.scenes, base.scenes);
  EXPECT_EQ(end.renders, base.renders);
  EXPECT_EQ(end.exports, base.exports);
  EXPECT_EQ(end.snapshots, base.snapshots);
}

}  // namespace
