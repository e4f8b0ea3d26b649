// The C ABI leak test (README "Sanitizers and leaks"): one process creates
// and releases 1,000 scenes over the whole ABI (textures from pixels and
// files, both material kinds, meshes with every attribute domain, instances,
// every light kind, worlds, edits and removals, failing calls with the error
// callback, loaded .pov and .glb scenes, exports) and renders 100 of them
// (tiny images, both integrators, passes, callbacks, cancel), releasing
// everything. In the normal build the resident set after the loop must stay
// within kRssBoundMiB of the resident set after a warm-up; under ASan the RSS
// bound is left out (its quarantine holds freed memory) and LeakSanitizer
// checks at exit; under valgrind run it with fewer iterations and without
// the OpenImageIO plugin (see no_oiio_):
//   LUCENT_LEAK_SCENES=20 LUCENT_LEAK_RENDERS=4 LUCENT_LEAK_NO_OIIO=1 valgrind --leak-check=full ...
#include <malloc.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "tests/capi/capi_test_util.h"

#if defined(__SANITIZE_ADDRESS__)
#define LUCENT_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LUCENT_TEST_ASAN 1
#endif
#endif

namespace {

using namespace capi_test;

// Growth of the resident set allowed over the 1,000 scenes and 100 renders
// (after malloc_trim). Measured on the normal build: 0.9 to 1.1 MiB without a
// leak; 23.5 MiB when 1 in 10 built scenes was not released, 35 MiB when the
// 100 loaded scenes were not, 49 MiB when the 100 renders were not.
constexpr double kRssBoundMiB = 8.0;

const std::string kPov = LUCENT_SOURCE_DIR "/reference/pov/scenes/whitted_classic.pov";
const std::string kGlb = LUCENT_SOURCE_DIR "/reference/cycles/scenes/textured.glb";
const std::string kPng = LUCENT_SOURCE_DIR "/tests/blender/data/checker.png";

int env_count(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

double rss_mib() {
  long pages = 0, resident = 0;
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return -1;
  if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = -1;
  std::fclose(f);
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// A 2 x 3 pixel binary PPM (read through the OpenImageIO plugin).
std::string write_ppm() {
  std::string path = std::string(LUCENT_BINARY_DIR) + "/capi_leaks.ppm";
  std::ofstream f(path, std::ios::binary);
  f << "P6\n2 3\n255\n";
  for (int i = 0; i < 6; ++i) f.put(char(40 * i)).put(char(200 - 30 * i)).put(char(17));
  return path;
}

struct Counters {
  std::atomic<int> errors{0}, progress{0}, passes{0};
};

void on_error(void* user, LucentStatus, const char* message) {
  if (message && *message) ++static_cast<Counters*>(user)->errors;
}

LucentLight light(int kind) {
  LucentLight l{};
  l.kind = kind;
  l.position[1] = 2;
  l.position[2] = 2;
  l.direction[2] = -1;
  l.intensity[0] = l.intensity[1] = l.intensity[2] = 3;
  l.radius = 0.1f;
  l.angle = 0.05f;
  l.inner_cone = 0.3f;
  l.outer_cone = 0.6f;
  l.axis_u[0] = 1;
  l.size[0] = l.size[1] = 0.5f;
  return l;
}

// One scene built with the verbs, edited, maybe rendered, then released.
class LeakLoop {
 public:
  explicit LeakLoop(Counters& c) : counters_(c), ppm_(write_ppm()), grid_(16) {
    for (int i = 0; i < 32 * 32; ++i)
      pixels_.insert(pixels_.end(), {float(i % 32) / 31.0f, float(i / 32) / 31.0f, 0.5f, 1.0f});
    size_t v = grid_.positions.size() / 3, t = grid_.indices.size() / 3;
    for (size_t i = 0; i < v; ++i) {
      normals_.insert(normals_.end(), {0, 0, 1});
      tangents_.insert(tangents_.end(), {1, 0, 0, 1});
    }
    for (size_t i = 0; i < t * 3; ++i) {
      uvs_.insert(uvs_.end(), {float(i % 7) / 7.0f, float(i % 5) / 5.0f});
      loops_.push_back(uint32_t(i));
      colors_.insert(colors_.end(), {0.8f, 0.5f, float(i % 3) / 2.0f, 1.0f});
    }
    for (size_t i = 0; i < t; ++i) mats_.push_back(int32_t(i % 2));
  }

  // Builds, edits and releases scene `i` on `dev`; renders it when `render`.
  void scene(LucentDevice* dev, int i, bool render) {
    LucentScene* s = nullptr;
    ASSERT_EQ(lucent_scene_create(dev, &s), LUCENT_OK) << last_error();
    LucentCamera cam = camera_at(4, 0.6f, 1.0f);
    cam.kind = i % 5 == 0 ? LUCENT_CAMERA_ORTHOGRAPHIC : LUCENT_CAMERA_PERSPECTIVE;
    cam.ortho_scale = 3;
    ASSERT_EQ(lucent_scene_set_camera(s, &cam), LUCENT_OK) << last_error();

    int32_t tex = -1, tex_lin = -1, tex_file = -1, tex_png = -1;
    ASSERT_EQ(lucent_scene_add_texture_pixels(s, pixels_.data(), 32, 32, 4, 0, &tex), LUCENT_OK);
    ASSERT_EQ(lucent_scene_add_texture_pixels(s, pixels_.data(), 16, 16, 3, 1, &tex_lin), LUCENT_OK);
    const std::string& file = no_oiio_ ? kPng : ppm_;
    ASSERT_EQ(lucent_scene_add_texture_file(s, file.c_str(), 0, &tex_file), LUCENT_OK) << last_error();
    if (i % 10 == 0) {
      ASSERT_EQ(lucent_scene_add_texture_file(s, kPng.c_str(), 1, &tex_png), LUCENT_OK) << last_error();
    }

    LucentPbrMaterial m;
    lucent_pbr_material_init(&m);
    m.base_color_texture = tex;
    m.roughness_texture = tex_lin;
    m.metallic_texture = tex_lin;
    m.normal_texture = tex_lin;
    m.emission_texture = tex_file;
    m.emission[0] = 0.2f;
    m.emission_strength = 1;
    m.alpha_mode = LUCENT_ALPHA_MASK;
    m.alpha_texture = tex;
    int32_t pbr = -1, pov = -1, glass = -1;
    ASSERT_EQ(lucent_scene_add_material(s, &m, &pbr), LUCENT_OK) << last_error();
    LucentPovMaterial p;
    lucent_pov_material_init(&p);
    p.reflection = 0.3f;
    p.phong = 0.5f;
    ASSERT_EQ(lucent_scene_add_pov_material(s, &p, &pov), LUCENT_OK) << last_error();
    lucent_pbr_material_init(&m);
    m.transmission = 1;
    m.ior = 1.45f;
    ASSERT_EQ(lucent_scene_add_material(s, &m, &glass), LUCENT_OK) << last_error();
    m.base_color_texture = tex_png >= 0 ? tex_png : tex;
    ASSERT_EQ(lucent_scene_update_material(s, glass, &m), LUCENT_OK) << last_error();

    LucentMeshData d = grid_.data();
    d.materials = mats_.data();
    d.normals = normals_.data();
    d.normals_domain = LUCENT_DOMAIN_VERTEX;
    d.uvs = uvs_.data();
    d.uvs_domain = LUCENT_DOMAIN_CORNER;
    d.tangents = tangents_.data();
    d.tangents_domain = LUCENT_DOMAIN_VERTEX;
    d.loop_indices = loops_.data();
    d.loop_count = loops_.size();
    d.colors = colors_.data();
    d.colors_domain = LUCENT_DOMAIN_LOOP;
    int32_t grid = -1, quad = -1, inst = -1, inst2 = -1;
    ASSERT_EQ(lucent_scene_add_mesh(s, &d, &grid), LUCENT_OK) << last_error();
    Quad q(0.4f, 0.3f, 0.2f, 0.5f);
    LucentMeshData qd = q.data();
    qd.uvs = q.uvs.data();
    ASSERT_EQ(lucent_scene_add_mesh(s, &qd, &quad), LUCENT_OK) << last_error();
    ASSERT_EQ(lucent_scene_add_instance(s, grid, kIdentity, &inst), LUCENT_OK) << last_error();
    std::vector<float> moved = translation(0.1f, 0, float(i % 3) * 0.1f);
    ASSERT_EQ(lucent_scene_add_instance(s, quad, moved.data(), &inst2), LUCENT_OK) << last_error();
    ASSERT_EQ(lucent_scene_set_instance_matrix(s, inst, moved.data()), LUCENT_OK) << last_error();
    ASSERT_EQ(lucent_scene_update_mesh(s, quad, &qd), LUCENT_OK) << last_error();
    if (i % 2) {
      ASSERT_EQ(lucent_scene_remove_instance(s, inst2), LUCENT_OK);
      ASSERT_EQ(lucent_scene_remove_mesh(s, quad), LUCENT_OK);
    }

    int32_t lights[5];
    for (int k = 0; k < 5; ++k) {
      LucentLight lk = light(k);
      ASSERT_EQ(lucent_scene_add_light(s, &lk, &lights[k]), LUCENT_OK) << last_error();
    }
    LucentLight l = light(LUCENT_LIGHT_SPOT);
    l.spot_falloff = 1;
    ASSERT_EQ(lucent_scene_update_light(s, lights[1], &l), LUCENT_OK) << last_error();
    ASSERT_EQ(lucent_scene_remove_light(s, lights[i % 5]), LUCENT_OK) << last_error();
    const float sky[3] = {0.1f, 0.2f, 0.3f};
    ASSERT_EQ(lucent_scene_set_world(s, sky, 1.0f), LUCENT_OK);
    if (i % 3 == 0) {
      const float turn[9] = {0, 0, 1, 0, 1, 0, -1, 0, 0};
      ASSERT_EQ(lucent_scene_set_world_texture(s, tex_lin, 0.5f, turn), LUCENT_OK) << last_error();
    }

    // Failing calls: each gives an error message and reaches the callback.
    uint32_t bad_index[3] = {0, 1, 99};
    LucentMeshData bad = mesh(q.positions, {0, 1, 2});
    bad.indices = bad_index;
    int32_t ignored = -1;
    EXPECT_EQ(lucent_scene_add_mesh(s, &bad, &ignored), LUCENT_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lucent_scene_add_instance(s, 12345, kIdentity, &ignored), LUCENT_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lucent_scene_add_texture_file(s, "/nonexistent/leak.png", 0, &ignored), LUCENT_ERROR_IO);

    if (render) render_once(s, i, renders_ % 2 ? LUCENT_INTEGRATOR_PATH : LUCENT_INTEGRATOR_AUTO);
    lucent_scene_release(s);
    ++built_;
  }

  // A loaded scene (.pov or .glb), exported and rendered when `render`.
  void loaded(LucentDevice* dev, int i, bool render) {
    LucentScene* s = nullptr;
    const std::string& path = (i / 20) % 2 ? kGlb : kPov;
    ASSERT_EQ(lucent_scene_load_file(dev, path.c_str(), 8, 6, &s), LUCENT_OK) << last_error();
    {
      LucentExport* e = nullptr;
      ASSERT_EQ(lucent_scene_export(s, 1, &e), LUCENT_OK) << last_error();
      int32_t n = 0, w = 0, nl = 0;
      ASSERT_EQ(lucent_export_object_count(e, &n), LUCENT_OK);
      EXPECT_GT(n, 0);
      LucentExportObject o;
      for (int32_t k = 0; k < n; ++k) ASSERT_EQ(lucent_export_object(e, k, &o), LUCENT_OK);
      ASSERT_EQ(lucent_export_warning_count(e, &w), LUCENT_OK);
      for (int32_t k = 0; k < w; ++k) EXPECT_NE(lucent_export_warning(e, k), nullptr);
      LucentCamera c;
      ASSERT_EQ(lucent_export_camera(e, &c), LUCENT_OK);
      ASSERT_EQ(lucent_export_light_count(e, &nl), LUCENT_OK);
      LucentLight l;
      for (int32_t k = 0; k < nl; ++k) ASSERT_EQ(lucent_export_light(e, k, &l), LUCENT_OK);
      lucent_export_release(e);
    }
    if (render) render_once(s, i, LUCENT_INTEGRATOR_AUTO);  // Whitted for .pov, path for .glb
    lucent_scene_release(s);
    ++loaded_;
  }

 private:
  void render_once(LucentScene* s, int i, int32_t integrator) {
    LucentRenderSettings st = settings(8, 6, 2);
    st.integrator = integrator;
    st.progressive = i % 2;
    st.passes = (1u << LUCENT_PASS_DEPTH) | (1u << LUCENT_PASS_NORMAL) | (1u << LUCENT_PASS_ALBEDO);
    st.threads = 2;
    LucentRender* r = nullptr;
    ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK) << last_error();
    ASSERT_EQ(lucent_render_set_pass_callback(
                  r, [](void* u, int32_t, const float*, int32_t, int32_t) { ++static_cast<Counters*>(u)->passes; },
                  &counters_),
              LUCENT_OK);
    if (i % 7 == 0) {  // a cancelled run first: the next one renders
      ASSERT_EQ(lucent_render_cancel(r), LUCENT_OK);
      EXPECT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_ERROR_CANCELLED);
    }
    ASSERT_EQ(lucent_render_run(r, [](void* u, double, int32_t) { ++static_cast<Counters*>(u)->progress; }, &counters_),
              LUCENT_OK)
        << last_error();
    std::vector<float> px(size_t(st.width) * size_t(st.height) * 4), depth(size_t(st.width) * size_t(st.height));
    ASSERT_EQ(lucent_render_read_pixels(r, px.data(), px.size()), LUCENT_OK);
    ASSERT_EQ(lucent_render_read_pass(r, LUCENT_PASS_DEPTH, depth.data(), depth.size()), LUCENT_OK) << last_error();
    double done = 0, sum = 0;
    ASSERT_EQ(lucent_render_poll(r, &done, nullptr, nullptr), LUCENT_OK);
    EXPECT_EQ(done, 1.0);
    EXPECT_NE(std::string(lucent_render_integrator(r)), "");
    for (float v : px) {
      ASSERT_TRUE(std::isfinite(v));
      sum += v;
    }
    EXPECT_GT(sum, 0.0) << "scene " << i << " rendered black";
    lucent_render_release(r);
    ++renders_;
  }

 public:
  int built_ = 0, loaded_ = 0, renders_ = 0;

 private:
  Counters& counters_;
  std::string ppm_;
  // LUCENT_LEAK_NO_OIIO=1 reads the PNG (libpng) instead of the PPM, so the
  // OpenImageIO plugin is never loaded: valgrind 3.19 stops with SIGILL at an
  // RDTSCP in libhwy's initialiser (an OpenImageIO dependency) when it is.
  bool no_oiio_ = env_count("LUCENT_LEAK_NO_OIIO", 0) != 0;
  Grid grid_;
  std::vector<float> pixels_, normals_, tangents_, uvs_, colors_;
  std::vector<uint32_t> loops_;
  std::vector<int32_t> mats_;
};

// `scenes` scenes (one in ten loaded from a file, alternately .pov and .glb),
// `renders` of them rendered (every scenes/renders-th: built and loaded ones
// alternately); a new device every 100 scenes.
void run_loop(LeakLoop& loop, Counters& c, int scenes, int renders) {
  int every = renders > 0 ? std::max(1, scenes / renders) : scenes + 1;
  LucentDevice* dev = nullptr;
  for (int i = 0; i < scenes; ++i) {
    if (i % 100 == 0) {
      lucent_device_release(dev);
      ASSERT_EQ(lucent_device_create(2, &dev), LUCENT_OK);
      ASSERT_EQ(lucent_device_set_error_callback(dev, on_error, &c), LUCENT_OK);
    }
    bool render = i % every == every - 1 && loop.renders_ < renders;
    if (i % 20 == 5 || (render && (i / every) % 2))
      loop.loaded(dev, i, render);
    else
      loop.scene(dev, i, render);
    if (testing::Test::HasFatalFailure()) break;
  }
  lucent_device_release(dev);
}

TEST(CApiLeaks, ThousandScenesAndHundredRendersReleaseEverything) {
  const int scenes = env_count("LUCENT_LEAK_SCENES", 1000);
  const int renders = env_count("LUCENT_LEAK_RENDERS", 100);
  Counters c;
  LeakLoop loop(c);
  // Warm-up: thread pools, the OIIO plugin, caches and allocator arenas.
  run_loop(loop, c, std::min(scenes, 100), std::min(renders, 10));
  ASSERT_FALSE(HasFatalFailure());
  malloc_trim(0);
  const double warm = rss_mib();
  loop.built_ = loop.loaded_ = loop.renders_ = 0;
  const int errors_before = c.errors;
  run_loop(loop, c, scenes, renders);
  ASSERT_FALSE(HasFatalFailure());
  malloc_trim(0);
  const double after = rss_mib();
  EXPECT_EQ(loop.built_ + loop.loaded_, scenes);
  EXPECT_EQ(loop.renders_, renders);
  EXPECT_GE(c.errors - errors_before, 3 * loop.built_) << "the error callback saw the failing calls";
  EXPECT_GT(c.progress.load(), 0);
  EXPECT_GE(c.passes.load(), renders);
  std::printf("leak loop: %d scenes (%d built, %d loaded), %d renders; RSS %.1f MiB after the warm-up, %.1f MiB after (growth %.2f MiB)\n",
              scenes, loop.built_, loop.loaded_, loop.renders_, warm, after, after - warm);
#ifdef LUCENT_TEST_ASAN
  std::printf("leak loop: ASan build: the RSS bound is left to LeakSanitizer's check at exit\n");
#else
  if (scenes >= 1000 && renders >= 100) {
    EXPECT_LT(after - warm, kRssBoundMiB) << "the resident set grew over the loop: a leak";
  }
#endif
}

}  // namespace
