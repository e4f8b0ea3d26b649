// LucentMeshData through the C ABI: the three domains (vertex, corner,
// loop) give the same render, every array is checked with a message naming
// it and the index, zero-length normals are repaired, and a 1M-triangle mesh
// is taken in well under 0.5 s of CPU time (the best of three tries).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "tests/capi/capi_test_util.h"

namespace {

using namespace capi_test;

// A quad lit by its emission texture: 4 rows, bottom two red, top two green
// (row 0 at the bottom, as Blender stores image.pixels).
struct TexturedQuad {
  LucentScene* scene = make_scene(0.0f);
  int32_t material = -1;
  TexturedQuad() {
    const float px[4 * 3] = {1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0};
    int32_t tex = -1;
    EXPECT_EQ(lucent_scene_add_texture_pixels(scene, px, 1, 4, 3, 1, &tex), LUCENT_OK) << last_error();
    LucentPbrMaterial m = glow(1, 1, 1);
    m.emission_texture = tex;
    EXPECT_EQ(lucent_scene_add_material(scene, &m, &material), LUCENT_OK) << last_error();
  }
  ~TexturedQuad() { lucent_scene_release(scene); }
  std::vector<float> shot(const LucentMeshData& d) {
    int32_t mesh = -1;
    EXPECT_EQ(lucent_scene_add_mesh(scene, &d, &mesh), LUCENT_OK) << last_error();
    int32_t inst = -1;
    EXPECT_EQ(lucent_scene_add_instance(scene, mesh, kIdentity, &inst), LUCENT_OK);
    std::vector<float> px = render(scene, settings(40, 40));
    EXPECT_EQ(lucent_scene_remove_mesh(scene, mesh), LUCENT_OK);
    return px;
  }
};

TEST(CApiMesh, UvsAreFlippedToBlendersBottomRow) {
  TexturedQuad t;
  Quad q(0.5f);
  LucentMeshData d = q.data();
  d.uvs = q.uvs.data();
  std::vector<float> px = t.shot(d);
  ASSERT_FALSE(px.empty());
  // Row 16 (from the bottom) sees v = 0.25..0.31 (red), row 23 v = 0.69..0.76 (green).
  EXPECT_NEAR(at(px, 40, 20, 16)[0], 1.0f, 1e-5);
  EXPECT_NEAR(at(px, 40, 20, 16)[1], 0.0f, 1e-5);
  EXPECT_NEAR(at(px, 40, 20, 23)[0], 0.0f, 1e-5);
  EXPECT_NEAR(at(px, 40, 20, 23)[1], 1.0f, 1e-5);
}

TEST(CApiMesh, VertexCornerAndLoopDomainsRenderAlike) {
  TexturedQuad t;
  Quad q(0.5f);
  const std::vector<float> normals{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  LucentMeshData d = q.data();
  d.uvs = q.uvs.data();
  d.normals = normals.data();
  std::vector<float> by_vertex = t.shot(d);
  // Per corner: 6 entries in triangle order.
  std::vector<float> corner_uvs, corner_normals;
  for (uint32_t i : q.indices) {
    corner_uvs.insert(corner_uvs.end(), {q.uvs[2 * i], q.uvs[2 * i + 1]});
    corner_normals.insert(corner_normals.end(), {0, 0, 1});
  }
  d.uvs = corner_uvs.data();
  d.uvs_domain = LUCENT_DOMAIN_CORNER;
  EXPECT_EQ(t.shot(d), by_vertex);
  d.normals = corner_normals.data();
  d.normals_domain = LUCENT_DOMAIN_CORNER;
  EXPECT_EQ(t.shot(d), by_vertex);
  // Per loop, Blender's way: 4 loops of one quad, read through loop_indices.
  const std::vector<uint32_t> loops{0, 1, 2, 0, 2, 3};
  d.normals = normals.data();
  d.normals_domain = LUCENT_DOMAIN_VERTEX;
  d.uvs = q.uvs.data();
  d.uvs_domain = LUCENT_DOMAIN_LOOP;
  d.loop_indices = loops.data();
  d.loop_count = 4;
  EXPECT_EQ(t.shot(d), by_vertex);
  // Loops in another order, and loops shared by two vertices (seams) with corners.
  const std::vector<uint32_t> loops2{3, 2, 1, 3, 1, 0};
  const std::vector<float> uvs2{0, 1, 1, 1, 1, 0, 0, 0};  // loop 3 -> vertex 0 -> uv (0, 0), ...
  d.loop_indices = loops2.data();
  d.uvs = uvs2.data();
  EXPECT_EQ(t.shot(d), by_vertex);
  const std::vector<uint32_t> loops3{0, 1, 2, 0, 2, 0};  // loop 0 belongs to vertices 0 and 3
  const std::vector<float> uvs3{0, 0, 1, 0, 1, 1};
  d.loop_indices = loops3.data();
  d.loop_count = 3;
  d.uvs = uvs3.data();
  std::vector<float> seam = t.shot(d);
  EXPECT_NE(seam, by_vertex) << "the last corner reads uv (0, 0) instead of (0, 1)";
  EXPECT_EQ(seam.size(), by_vertex.size());
}

TEST(CApiMesh, EveryArrayIsChecked) {
  LucentScene* s = make_scene();
  LucentPbrMaterial m;
  lucent_pbr_material_init(&m);
  ASSERT_EQ(lucent_scene_add_material(s, &m, nullptr), LUCENT_OK);
  Quad q(0.5f);
  int32_t id = -1;
  auto expect_bad = [&](const LucentMeshData& d, const std::string& words) {
    EXPECT_EQ(lucent_scene_add_mesh(s, &d, &id), LUCENT_ERROR_INVALID_ARGUMENT) << words;
    EXPECT_NE(last_error().find(words), std::string::npos) << last_error() << " (wanted: " << words << ")";
  };
  LucentMeshData d = q.data();
  d.struct_size = 8;
  expect_bad(d, "struct_size");
  d = q.data();
  d.positions = nullptr;
  expect_bad(d, "positions is null");
  d = q.data();
  d.indices = nullptr;
  expect_bad(d, "indices is null");
  d = q.data();
  d.triangle_count = 0;
  expect_bad(d, "triangle_count 0");
  std::vector<float> nan_pos = q.positions;
  nan_pos[7] = INFINITY;
  d = mesh(nan_pos, q.indices);
  expect_bad(d, "positions[7] is not finite");
  std::vector<uint32_t> bad_idx = q.indices;
  bad_idx[4] = 4;
  d = mesh(q.positions, bad_idx);
  expect_bad(d, "indices[4] is 4, but the mesh has 4 vertices");
  const int32_t mats[2] = {0, 5};
  d = q.data(mats);
  expect_bad(d, "materials[1] is 5");
  std::vector<float> normals(12, 0.0f);
  normals[4] = NAN;
  d = q.data();
  d.normals = normals.data();
  expect_bad(d, "normals[4] is not finite");
  d.normals_domain = 7;
  expect_bad(d, "normals_domain");
  d = q.data();
  d.uvs = q.uvs.data();
  d.uvs_domain = LUCENT_DOMAIN_LOOP;
  expect_bad(d, "loop_indices is null");
  const std::vector<uint32_t> loops{0, 1, 2, 0, 9, 3};
  d.loop_indices = loops.data();
  expect_bad(d, "loop_count is 0");
  d.loop_count = 4;
  expect_bad(d, "loop_indices[4] is 9");
  std::vector<float> colors(6 * 4, 1.0f);
  colors[21] = NAN;
  d = q.data();
  d.colors = colors.data();
  d.colors_domain = LUCENT_DOMAIN_CORNER;
  expect_bad(d, "colors[21] is not finite");
  d.colors = nullptr;
  std::vector<float> tangents(4 * 4, -INFINITY);
  d.tangents = tangents.data();
  expect_bad(d, "tangents[0] is not finite");
  // Zero-length normals are repaired (the face normal), not refused.
  std::vector<float> zero_normals(12, 0.0f);
  d = q.data();
  d.normals = zero_normals.data();
  EXPECT_EQ(lucent_scene_add_mesh(s, &d, &id), LUCENT_OK) << last_error();
  lucent_scene_release(s);
}

TEST(CApiMesh, AMillionTrianglesTakeWellUnderHalfASecond) {
  LucentScene* s = make_scene();
  const int n = 708;  // 708 x 708 quads: 1,002,528 triangles
  std::vector<float> pos, uvs;
  std::vector<uint32_t> idx;
  pos.reserve(size_t(n + 1) * (n + 1) * 3);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      pos.insert(pos.end(), {float(x) / n, float(y) / n, 0.0f});
      uvs.insert(uvs.end(), {float(x) / n, float(y) / n});
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      uint32_t a = uint32_t(y * (n + 1) + x), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
      idx.insert(idx.end(), {a, b, d, a, d, c});
    }
  std::vector<float> corner_normals(idx.size() * 3);
  for (size_t i = 0; i < idx.size(); ++i) corner_normals[3 * i + 2] = 1.0f;
  // The best of three, in CPU seconds of the whole process (all threads,
  // user and system): on a shared, loaded machine the wall time mostly
  // measures the other processes; the CPU time is what the call costs, and on
  // an idle machine the wall time is at most that. Both are printed.
  auto cpu_now = [] {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  };
  double wall = 0;
  auto timed_add = [&](const LucentMeshData& d) {
    double best = 1e9;
    wall = 1e9;
    for (int i = 0; i < 3; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      double c0 = cpu_now();
      int32_t id = -1;
      EXPECT_EQ(lucent_scene_add_mesh(s, &d, &id), LUCENT_OK) << last_error();
      best = std::min(best, cpu_now() - c0);
      wall = std::min(wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      EXPECT_EQ(lucent_scene_remove_mesh(s, id), LUCENT_OK);
    }
    return best;
  };
  LucentMeshData d = mesh(pos, idx);
  d.uvs = uvs.data();
  double by_vertex = timed_add(d), wall_vertex = wall;
  // Blender's way: normals and uvs per loop (4 loops per quad).
  std::vector<uint32_t> loops(idx.size());
  std::vector<float> loop_normals(size_t(n) * n * 4 * 3), loop_uvs(size_t(n) * n * 4 * 2);
  for (size_t q = 0; q < size_t(n) * n; ++q) {
    const uint32_t l = uint32_t(4 * q);
    const uint32_t quad_loops[6] = {l, l + 1, l + 3, l, l + 3, l + 2};  // a, b, d, a, d, c
    for (int k = 0; k < 6; ++k) {
      loops[6 * q + size_t(k)] = quad_loops[k];
      uint32_t v = idx[6 * q + size_t(k)];
      loop_uvs[2 * quad_loops[k]] = uvs[2 * v];
      loop_uvs[2 * quad_loops[k] + 1] = uvs[2 * v + 1];
      loop_normals[3 * quad_loops[k] + 2] = 1.0f;
    }
  }
  d.normals = loop_normals.data();
  d.normals_domain = LUCENT_DOMAIN_LOOP;
  d.uvs = loop_uvs.data();
  d.uvs_domain = LUCENT_DOMAIN_LOOP;
  d.loop_indices = loops.data();
  d.loop_count = loop_uvs.size() / 2;
  double by_loop = timed_add(d), wall_loop = wall;
  d.normals = corner_normals.data();
  d.normals_domain = LUCENT_DOMAIN_CORNER;
  double by_corner = timed_add(d), wall_corner = wall;
  std::printf("add_mesh of %zu triangles, CPU (wall) ms: %.0f (%.0f) with per-vertex uvs, %.0f (%.0f) with "
              "per-loop normals and uvs, %.0f (%.0f) with per-corner normals\n",
              idx.size() / 3, by_vertex * 1e3, wall_vertex * 1e3, by_loop * 1e3, wall_loop * 1e3, by_corner * 1e3,
              wall_corner * 1e3);
  EXPECT_LT(by_vertex, 0.5);
  EXPECT_LT(by_loop, 0.5);
  EXPECT_LT(by_corner, 0.5);
  lucent_scene_release(s);
}

}  // namespace
