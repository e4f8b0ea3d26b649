// Textures and materials through the C ABI: pixels and files (sRGB decoded
// unless linear), the alpha texture folded into the base colour (a mask cuts
// a hole), metallic and roughness textures replacing their constants, the
// world texture with its rotation, POV-Ray finish materials, and errors
// naming the file.
#include <cmath>
#include <fstream>

#include "tests/capi/capi_test_util.h"

namespace {

using namespace capi_test;

float srgb_to_linear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

// A quad in front of the camera with material `material`, rendered at 40 x 40.
std::vector<float> quad_shot(LucentScene* s, int32_t material, int samples = 1) {
  Quad q(0.5f);
  std::vector<int32_t> mats(2, material);
  LucentMeshData d = q.data(mats.data());
  d.uvs = q.uvs.data();
  int32_t mesh = -1;
  EXPECT_EQ(lucent_scene_add_mesh(s, &d, &mesh), LUCENT_OK) << last_error();
  EXPECT_EQ(lucent_scene_add_instance(s, mesh, kIdentity, nullptr), LUCENT_OK) << last_error();
  std::vector<float> px = render(s, settings(40, 40, samples));
  EXPECT_EQ(lucent_scene_remove_mesh(s, mesh), LUCENT_OK);
  return px;
}

TEST(CApiTextures, PixelsAreSrgbDecodedUnlessLinear) {
  LucentScene* s = make_scene();
  const float half[3] = {0.5f, 0.5f, 0.5f};
  int32_t srgb = -1, linear = -1, m_srgb = -1, m_linear = -1;
  ASSERT_EQ(lucent_scene_add_texture_pixels(s, half, 1, 1, 3, 0, &srgb), LUCENT_OK);
  ASSERT_EQ(lucent_scene_add_texture_pixels(s, half, 1, 1, 3, 1, &linear), LUCENT_OK);
  EXPECT_EQ(linear, srgb + 1);
  LucentPbrMaterial m = glow(1, 1, 1);
  m.emission_texture = srgb;
  ASSERT_EQ(lucent_scene_add_material(s, &m, &m_srgb), LUCENT_OK);
  m.emission_texture = linear;
  ASSERT_EQ(lucent_scene_add_material(s, &m, &m_linear), LUCENT_OK);
  std::vector<float> a = quad_shot(s, m_srgb), b = quad_shot(s, m_linear);
  EXPECT_NEAR(at(a, 40, 20, 20)[1], srgb_to_linear(0.5f), 1e-5);
  EXPECT_NEAR(at(b, 40, 20, 20)[1], 0.5f, 1e-5);
  lucent_scene_release(s);
}

TEST(CApiTextures, AnAlphaMaskCutsAHole) {
  LucentScene* s = make_scene(0.25f);
  const float alpha[2] = {0.0f, 1.0f};  // left texel transparent
  int32_t a = -1, mat = -1;
  ASSERT_EQ(lucent_scene_add_texture_pixels(s, alpha, 2, 1, 1, 1, &a), LUCENT_OK);
  LucentPbrMaterial m = glow(4, 0, 0);
  m.alpha_texture = a;
  m.alpha_mode = LUCENT_ALPHA_MASK;
  ASSERT_EQ(lucent_scene_add_material(s, &m, &mat), LUCENT_OK) << last_error();
  std::vector<float> px = quad_shot(s, mat);
  // Columns 14 and 25 see u = 0.12..0.18 and 0.82..0.88: bilinear with repeat
  // between texel centres 0.25 and 0.75 gives alpha below 0.27 and above 0.73.
  EXPECT_NEAR(at(px, 40, 14, 20)[0], 0.25f, 1e-5) << "the world through the hole";
  EXPECT_NEAR(at(px, 40, 25, 20)[0], 4.0f, 1e-5);
  lucent_scene_release(s);
}

// With a black base colour a metal reflects nothing and a rough dielectric a
// little of a white world: the textures' values win over the constants.
TEST(CApiTextures, MetallicAndRoughnessTexturesReplaceTheirConstants) {
  LucentScene* s = make_scene(1.0f);
  const float one[1] = {1.0f}, zero[1] = {0.0f};
  const float rough4[4] = {1, 1, 1, 1};  // another size than the metallic texture
  int32_t t1 = -1, t0 = -1, tr = -1, metal = -1, plastic = -1;
  ASSERT_EQ(lucent_scene_add_texture_pixels(s, one, 1, 1, 1, 1, &t1), LUCENT_OK);
  ASSERT_EQ(lucent_scene_add_texture_pixels(s, zero, 1, 1, 1, 1, &t0), LUCENT_OK);
  ASSERT_EQ(lucent_scene_add_texture_pixels(s, rough4, 2, 2, 1, 1, &tr), LUCENT_OK);
  LucentPbrMaterial m;
  lucent_pbr_material_init(&m);
  m.base_color[0] = m.base_color[1] = m.base_color[2] = 0;
  m.roughness = 0.0f;
  m.roughness_texture = tr;
  m.metallic = 0.0f;
  m.metallic_texture = t1;
  ASSERT_EQ(lucent_scene_add_material(s, &m, &metal), LUCENT_OK) << last_error();
  m.metallic = 1.0f;
  m.metallic_texture = t0;
  ASSERT_EQ(lucent_scene_add_material(s, &m, &plastic), LUCENT_OK) << last_error();
  std::vector<float> a = quad_shot(s, metal, 16), b = quad_shot(s, plastic, 16);
  double ma = 0, mb = 0;
  for (int y = 16; y < 24; ++y)
    for (int x = 16; x < 24; ++x) {
      ma += at(a, 40, x, y)[1] / 64.0;
      mb += at(b, 40, x, y)[1] / 64.0;
    }
  std::printf("black rough metal %.4f, black rough dielectric %.4f (white world)\n", ma, mb);
  // Measured: 0.0000 and 0.0124 (a GGX dielectric layer at roughness 1 reflects
  // about 1.2 % of a white world head-on); a black metal reflects nothing.
  EXPECT_LT(ma, 0.001);
  EXPECT_GT(mb, 0.006);
  lucent_scene_release(s);
}

TEST(CApiTextures, TheWorldTextureAndItsRotation) {
  LucentScene* s = make_scene();
  // 8 x 1: u < 0.5 red, u > 0.5 green; the camera looks down -Z: u = 0.25.
  std::vector<float> px;
  for (int i = 0; i < 8; ++i) px.insert(px.end(), {i < 4 ? 2.0f : 0.0f, i < 4 ? 0.0f : 3.0f, 0.0f});
  int32_t t = -1;
  ASSERT_EQ(lucent_scene_add_texture_pixels(s, px.data(), 8, 1, 3, 1, &t), LUCENT_OK);
  ASSERT_EQ(lucent_scene_set_world_texture(s, t, 0.5f, nullptr), LUCENT_OK) << last_error();
  std::vector<float> a = render(s, settings(8, 8));
  EXPECT_NEAR(at(a, 8, 4, 4)[0], 1.0f, 1e-5);
  EXPECT_NEAR(at(a, 8, 4, 4)[1], 0.0f, 1e-5);
  const float half_turn[9] = {-1, 0, 0, 0, 1, 0, 0, 0, -1};  // about Y: -Z looks up u = 0.75
  ASSERT_EQ(lucent_scene_set_world_texture(s, t, 0.5f, half_turn), LUCENT_OK);
  std::vector<float> b = render(s, settings(8, 8));
  EXPECT_NEAR(at(b, 8, 4, 4)[0], 0.0f, 1e-5);
  EXPECT_NEAR(at(b, 8, 4, 4)[1], 1.5f, 1e-5);
  lucent_scene_release(s);
}

TEST(CApiTextures, FilesAreReadAndBadOnesNamed) {
  // A 1 x 4 binary PPM: the top two rows white, the bottom two (255, 128, 0).
  std::string path = std::string(LUCENT_BINARY_DIR) + "/capi_texture.ppm";
  {
    std::ofstream f(path, std::ios::binary);
    f << "P6\n1 4\n255\n";
    const unsigned char bytes[12] = {255, 255, 255, 255, 255, 255, 255, 128, 0, 255, 128, 0};
    f.write(reinterpret_cast<const char*>(bytes), 12);
  }
  LucentScene* s = make_scene();
  int32_t t = -1, mat = -1;
  ASSERT_EQ(lucent_scene_add_texture_file(s, path.c_str(), 0, &t), LUCENT_OK) << last_error();
  LucentPbrMaterial m = glow(1, 1, 1);
  m.emission_texture = t;
  ASSERT_EQ(lucent_scene_add_material(s, &m, &mat), LUCENT_OK);
  std::vector<float> px = quad_shot(s, mat);
  // The file's top row is the image's top (v = 1 in Blender's uvs).
  EXPECT_NEAR(at(px, 40, 20, 24)[2], 1.0f, 1e-5);
  EXPECT_NEAR(at(px, 40, 20, 15)[1], srgb_to_linear(128.0f / 255.0f), 1e-4);
  EXPECT_NEAR(at(px, 40, 20, 15)[2], 0.0f, 1e-5);

  EXPECT_EQ(lucent_scene_add_texture_file(s, "/nonexistent/wood.png", 0, &t), LUCENT_ERROR_IO);
  EXPECT_NE(last_error().find("/nonexistent/wood.png"), std::string::npos) << last_error();
  std::string broken = std::string(LUCENT_BINARY_DIR) + "/capi_broken.png";
  std::ofstream(broken) << "not a png at all";
  EXPECT_EQ(lucent_scene_add_texture_file(s, broken.c_str(), 0, &t), LUCENT_ERROR_IO);
  EXPECT_NE(last_error().find("capi_broken.png"), std::string::npos) << last_error();
  lucent_scene_release(s);
}

// A POV-Ray finish material renders with Whitted (AUTO picks it): ambient
// times the pigment with no lights.
TEST(CApiTextures, PovMaterialsRenderWithWhitted) {
  LucentScene* s = nullptr;
  ASSERT_EQ(lucent_scene_create(nullptr, &s), LUCENT_OK);
  LucentCamera c = camera_at(5, 0.5f, 1.0f);
  ASSERT_EQ(lucent_scene_set_camera(s, &c), LUCENT_OK);
  LucentPovMaterial p;
  lucent_pov_material_init(&p);
  p.color[0] = 1.0f;
  p.color[1] = 0.5f;
  p.color[2] = 0.0f;
  p.ambient = 0.5f;
  int32_t mat = -1;
  ASSERT_EQ(lucent_scene_add_pov_material(s, &p, &mat), LUCENT_OK) << last_error();
  Quad q(0.5f);
  LucentMeshData d = q.data();
  int32_t mesh = -1;
  ASSERT_EQ(lucent_scene_add_mesh(s, &d, &mesh), LUCENT_OK);
  ASSERT_EQ(lucent_scene_add_instance(s, mesh, kIdentity, nullptr), LUCENT_OK);
  LucentRenderSettings st = settings(40, 40);
  st.integrator = LUCENT_INTEGRATOR_AUTO;
  LucentRender* r = nullptr;
  ASSERT_EQ(lucent_render_create(s, &st, &r), LUCENT_OK);
  ASSERT_EQ(lucent_render_run(r, nullptr, nullptr), LUCENT_OK) << last_error();
  EXPECT_STREQ(lucent_render_integrator(r), "whitted");
  std::vector<float> px(40 * 40 * 4);
  ASSERT_EQ(lucent_render_read_pixels(r, px.data(), px.size()), LUCENT_OK);
  EXPECT_NEAR(at(px, 40, 20, 20)[0], 0.5f, 1e-4);
  EXPECT_NEAR(at(px, 40, 20, 20)[1], 0.25f, 1e-4);
  EXPECT_NEAR(at(px, 40, 2, 2)[0], 0.0f, 1e-6);
  lucent_render_release(r);
  lucent_scene_release(s);
}

}  // namespace
