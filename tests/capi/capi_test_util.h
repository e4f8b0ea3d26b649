// Helpers the C ABI tests share: mesh data for a quad, a camera looking down
// -Z, a scene with a world colour, and a render read back as RGBA floats
// (row 0 at the bottom). Only lucent.h is used, as a host would.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "capi/include/lucent.h"

namespace capi_test {

inline const float kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

// A matrix that moves by (x, y, z).
inline std::vector<float> translation(float x, float y, float z) {
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1};
}

// Per-vertex mesh data over caller arrays.
inline LucentMeshData mesh(const std::vector<float>& positions, const std::vector<uint32_t>& indices,
                           const int32_t* materials = nullptr) {
  LucentMeshData d{};
  d.struct_size = sizeof(LucentMeshData);
  d.positions = positions.data();
  d.vertex_count = positions.size() / 3;
  d.indices = indices.data();
  d.triangle_count = indices.size() / 3;
  d.materials = materials;
  return d;
}

// A square of side 2 * half in the z = z0 plane, centred at (cx, cy), facing +z
// (corners counter-clockwise from the bottom left).
struct Quad {
  std::vector<float> positions;
  std::vector<uint32_t> indices{0, 1, 2, 0, 2, 3};
  std::vector<float> uvs{0, 0, 1, 0, 1, 1, 0, 1};  // Blender's: v = 0 at the bottom
  Quad(float half, float cx = 0, float cy = 0, float z0 = 0)
      : positions{cx - half, cy - half, z0, cx + half, cy - half, z0, cx + half, cy + half, z0, cx - half, cy + half, z0} {}
  LucentMeshData data(const int32_t* materials = nullptr) const { return mesh(positions, indices, materials); }
};

// An n x n grid of quads (2 n^2 triangles) over [-1, 1]^2 in the z = 0 plane.
struct Grid {
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  explicit Grid(int n) {
    positions.reserve(size_t(n + 1) * size_t(n + 1) * 3);
    indices.reserve(size_t(n) * size_t(n) * 6);
    for (int y = 0; y <= n; ++y)
      for (int x = 0; x <= n; ++x)
        positions.insert(positions.end(), {-1.0f + 2.0f * float(x) / float(n), -1.0f + 2.0f * float(y) / float(n), 0.0f});
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        uint32_t a = uint32_t(y * (n + 1) + x), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
        indices.insert(indices.end(), {a, b, d, a, d, c});
      }
  }
  LucentMeshData data() const { return mesh(positions, indices); }
};

// A perspective camera at (0, 0, z) looking down -Z.
inline LucentCamera camera_at(float z, float yfov, float aspect) {
  LucentCamera c;
  lucent_camera_init(&c);
  c.position[2] = z;
  c.yfov = yfov;
  c.aspect = aspect;
  return c;
}

// An emissive, black, purely diffuse material (radiance = strength * colour).
inline LucentPbrMaterial glow(float r, float g, float b, float strength = 1.0f) {
  LucentPbrMaterial m;
  lucent_pbr_material_init(&m);
  m.base_color[0] = m.base_color[1] = m.base_color[2] = 0;
  m.specular = 0;
  m.roughness = 1;
  m.emission[0] = r;
  m.emission[1] = g;
  m.emission[2] = b;
  m.emission_strength = strength;
  return m;
}

// A scene: an empty world of `world` radiance and a camera at z = 5.
inline LucentScene* make_scene(float world = 0.0f, float aspect = 1.0f, LucentDevice* device = nullptr) {
  LucentScene* s = nullptr;
  EXPECT_EQ(lucent_scene_create(device, &s), LUCENT_OK) << lucent_last_error();
  LucentCamera c = camera_at(5, 0.5f, aspect);
  EXPECT_EQ(lucent_scene_set_camera(s, &c), LUCENT_OK) << lucent_last_error();
  const float w[3] = {world, world, world};
  EXPECT_EQ(lucent_scene_set_world(s, w, 1.0f), LUCENT_OK);
  return s;
}

inline LucentRenderSettings settings(int w, int h, int samples = 1) {
  LucentRenderSettings s;
  lucent_render_settings_init(&s);
  s.width = w;
  s.height = h;
  s.samples = samples;
  s.integrator = LUCENT_INTEGRATOR_PATH;
  return s;
}

// Renders `scene` and returns its pixels (empty on failure, with a test failure).
inline std::vector<float> render(const LucentScene* scene, const LucentRenderSettings& s) {
  LucentRender* r = nullptr;
  std::vector<float> px;
  EXPECT_EQ(lucent_render_create(scene, &s, &r), LUCENT_OK) << lucent_last_error();
  if (!r) return px;
  EXPECT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_OK) << lucent_last_error();
  px.resize(size_t(s.width) * size_t(s.height) * 4);
  EXPECT_EQ(lucent_render_read_pixels(r, px.data(), px.size()), LUCENT_OK) << lucent_last_error();
  lucent_render_release(r);
  return px;
}

// Pixel (x, y) (y = 0 the bottom row) of an RGBA image `w` wide.
inline const float* at(const std::vector<float>& px, int w, int x, int y) {
  return &px[(size_t(y) * size_t(w) + size_t(x)) * 4];
}

inline std::string last_error() { return lucent_last_error(); }

}  // namespace capi_test
