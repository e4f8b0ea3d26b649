// Textures keep their images' precision (core/desc/image_pixels.h): 8-bit,
// 16-bit and float images sample exactly (bit for bit: tolerance 0) as the
// RGBA float copy textures used to make of them (values normalised as
// v * (1 / max) in single precision, grey widened to RGB, a missing alpha 1,
// sRGB decoded once), for every channel count, in linear and sRGB slots,
// with nearest and bilinear filtering, every wrap mode and a texture
// transform; the texture and the environment share the image's buffer; the
// glTF importer keeps 8- and 16-bit PNGs and 8-bit JPEGs as they are stored.
#include <gtest/gtest.h>

#include "core/image/image_io.h"
#include "core/image/png_codec.h"
#include "core/lights/environment.h"
#include "core/materials/image_texture.h"
#include "core/scene/scene.h"
#include "tests/gltf/gltf_test_util.h"

namespace lucent {
namespace {

constexpr int kW = 5, kH = 3;

// Deterministic pseudo-random integers.
struct Lcg {
  uint32_t s = 12345;
  uint32_t next() { return s = s * 1664525u + 1013904223u; }
  double unit() { return (next() >> 8) / double(1 << 24); }
};

// An image of each precision with the same random integer contents, and
// the former float path's RGBA texels of it.
struct Case {
  ImageDesc image;
  std::vector<float> normalised;  // what normalized_pixels() gave the old texture
};

Case make_case(PixelType type, int channels, uint32_t seed) {
  Lcg rng{seed};
  const size_t n = size_t(kW) * kH * size_t(channels);
  Case c;
  c.image.name = "case";
  c.image.width = kW;
  c.image.height = kH;
  c.image.channels = channels;
  c.normalised.resize(n);
  if (type == PixelType::U8) {
    std::vector<uint8_t> v(n);
    for (size_t i = 0; i < n; ++i) {
      v[i] = uint8_t(rng.next() >> 24);
      c.normalised[i] = float(v[i]) * (1.0f / 255.0f);
    }
    v[0] = 0;  // both ends of the range
    c.normalised[0] = 0.0f;
    v[n - 1] = 255;
    c.normalised[n - 1] = 1.0f;
    c.image.pixels = std::move(v);
  } else if (type == PixelType::U16) {
    std::vector<uint16_t> v(n);
    for (size_t i = 0; i < n; ++i) {
      v[i] = uint16_t(rng.next() >> 16);
      c.normalised[i] = float(v[i]) * (1.0f / 65535.0f);
    }
    c.image.pixels = std::move(v);
  } else {
    std::vector<float> v(n);
    for (size_t i = 0; i < n; ++i) v[i] = c.normalised[i] = float(rng.unit() * 1.2 - 0.1);
    c.image.pixels = std::move(v);
  }
  return c;
}

// The former ImageTexture's texels (RGBA floats, sRGB decoded once) as a
// float RGBA image: a linear texture of it samples as the old one did.
ImageDesc old_texels(const Case& c, bool srgb) {
  const int ch = c.image.channels;
  std::vector<float> rgba;
  for (size_t i = 0; i < size_t(kW) * kH; ++i) {
    const float* p = c.normalised.data() + i * size_t(ch);
    float t[4];
    if (ch < 3) {
      t[0] = t[1] = t[2] = p[0];
      t[3] = ch == 2 ? p[1] : 1.0f;
    } else {
      t[0] = p[0], t[1] = p[1], t[2] = p[2];
      t[3] = ch >= 4 ? p[3] : 1.0f;
    }
    if (srgb)
      for (int k = 0; k < 3; ++k) t[k] = srgb_decode(t[k]);
    rgba.insert(rgba.end(), t, t + 4);
  }
  ImageDesc d = c.image;
  d.channels = 4;
  d.pixels = std::move(rgba);
  return d;
}

const char* type_name(PixelType t) {
  return t == PixelType::U8 ? "u8" : t == PixelType::U16 ? "u16" : "f32";
}

TEST(TexturePrecision, EveryTypeAndChannelCountSamplesAsTheFloatCopyDid) {
  const TextureWrap wraps[] = {TextureWrap::Repeat, TextureWrap::ClampToEdge,
                               TextureWrap::MirroredRepeat};
  int compared = 0;
  for (PixelType type : {PixelType::U8, PixelType::U16, PixelType::F32})
    for (int ch = 1; ch <= 4; ++ch)
      for (bool srgb : {false, true}) {
        Case c = make_case(type, ch, uint32_t(100 * ch + int(type)));
        ImageTexture now(c.image, srgb), before(old_texels(c, srgb), false);
        std::string what = std::string(type_name(type)) + " " + std::to_string(ch) + " channels" +
                           (srgb ? " sRGB" : " linear");
        for (int y = -2; y < kH + 2; ++y)
          for (int x = -2; x < kW + 2; ++x)
            ASSERT_EQ(now.texel(x, y, TextureWrap::Repeat, TextureWrap::MirroredRepeat),
                      before.texel(x, y, TextureWrap::Repeat, TextureWrap::MirroredRepeat))
                << what << " texel " << x << "," << y;
        Lcg rng{uint32_t(7 + ch)};
        for (int i = 0; i < 400; ++i) {
          TextureRef ref;
          ref.image = 0;
          ref.wrap_s = wraps[i % 3];
          ref.wrap_t = wraps[(i / 3) % 3];
          ref.mag_filter = (i / 9) % 2 ? TextureFilter::Nearest : TextureFilter::Linear;
          if (i % 4 == 0) {  // KHR_texture_transform
            ref.offset = {0.3, -0.2};
            ref.rotation = 0.7;
            ref.scale = {1.5, 0.75};
          }
          ref.texcoord = i % 5 == 0 ? 1 : 0;
          Vec2 uv0(rng.unit() * 5 - 2, rng.unit() * 5 - 2), uv1(rng.unit(), rng.unit());
          Vec4 a = now.sample(ref, uv0, uv1), b = before.sample(ref, uv0, uv1);
          ASSERT_EQ(a, b) << what << " sample " << i << " at " << uv0.x << "," << uv0.y;
          ++compared;
        }
      }
  EXPECT_EQ(compared, 3 * 4 * 2 * 400);
}

TEST(TexturePrecision, ValuesAreNormalisedAsDecodedImagesWere) {
  ImageDesc d;
  d.width = 2;
  d.height = 1;
  d.channels = 2;
  d.pixels = std::vector<uint8_t>{0, 51, 128, 255};
  EXPECT_EQ(d.pixels.type(), PixelType::U8);
  EXPECT_EQ(d.pixels.bytes(), 4u);
  EXPECT_EQ(d.pixels[1], 51.0f * (1.0f / 255.0f));
  EXPECT_EQ(d.pixels[3], 1.0f);
  ImageTexture t(d, true);
  // Grey + alpha in an sRGB slot: grey decoded, alpha as stored.
  Vec4 v = t.texel(1, 0, TextureWrap::Repeat, TextureWrap::Repeat);
  EXPECT_EQ(v, Vec4(srgb_decode(128.0f / 255.0f), srgb_decode(128.0f / 255.0f),
                    srgb_decode(128.0f / 255.0f), 1.0f));
  EXPECT_NEAR(v.x, 0.2158605, 1e-6);  // ((128 / 255 + 0.055) / 1.055)^2.4
  ImagePixels deep = std::vector<uint16_t>{0, 32768, 65535};
  EXPECT_EQ(deep.bytes(), 6u);
  EXPECT_EQ(deep[1], 32768.0f * (1.0f / 65535.0f));
  EXPECT_EQ(deep[2], 1.0f);
}

TEST(TexturePrecision, TexturesShareTheImagesBuffer) {
  for (PixelType type : {PixelType::U8, PixelType::U16, PixelType::F32}) {
    Case c = make_case(type, 3, 1);
    ImageTexture lin(c.image, false), srgb(c.image, true);
    EXPECT_TRUE(lin.pixels().shares_buffer_with(c.image.pixels)) << type_name(type);
    // An integer image decodes sRGB through a table; only floats get a decoded copy.
    EXPECT_EQ(srgb.pixels().shares_buffer_with(c.image.pixels), type != PixelType::F32)
        << type_name(type);
    ImageDesc copy = c.image;  // copies of the description share it too
    EXPECT_TRUE(copy.pixels.shares_buffer_with(c.image.pixels));
  }
  ImagePixels none;
  EXPECT_FALSE(none.shares_buffer_with(ImagePixels()));
}

TEST(TexturePrecision, FloatsThatAreEightBitValuesNarrowLosslessly) {
  std::vector<float> bytes_as_floats;
  for (int v = 0; v < 256; ++v) bytes_as_floats.push_back(float(v) * (1.0f / 255.0f));
  ImagePixels p = ImagePixels::narrowed(bytes_as_floats);
  ASSERT_EQ(p.type(), PixelType::U8);
  for (size_t i = 0; i < bytes_as_floats.size(); ++i) ASSERT_EQ(p[i], bytes_as_floats[i]) << i;
  // Any other value keeps the image float: 0.5 is not v / 255, nor is 2 or -0.
  for (float odd : {0.5f, 2.0f, -0.0f, -1.0f}) {
    std::vector<float> v = bytes_as_floats;
    v[7] = odd;
    ImagePixels q = ImagePixels::narrowed(v);
    EXPECT_EQ(q.type(), PixelType::F32) << odd;
    EXPECT_EQ(q[7], odd);
  }
}

TEST(TexturePrecision, EnvironmentReadsIntegerMapsAsTheirFloats) {
  for (PixelType type : {PixelType::U8, PixelType::U16})
    for (int ch : {1, 3, 4}) {
      Case c = make_case(type, ch, 9);
      ImageDesc as_float = c.image;
      as_float.pixels = c.normalised;
      EnvironmentDesc e;
      e.strength = 2.0;
      Environment a(e, &c.image), b(e, &as_float);
      EXPECT_EQ(a.power(), b.power());
      Lcg rng{3};
      for (int i = 0; i < 50; ++i) {
        Vec3 d = Environment::uv_to_direction(Vec2(rng.unit(), rng.unit()));
        ASSERT_EQ(a.radiance(d), b.radiance(d)) << type_name(type) << " " << ch;
        ASSERT_EQ(a.pdf(d), b.pdf(d));
      }
    }
}

// A PNG of the given bits and channels holding `values` (row-major).
std::vector<unsigned char> png(int w, int h, int channels, int bits,
                               const std::vector<int>& values) {
  std::vector<uint8_t> v8(values.begin(), values.end());
  std::vector<uint16_t> v16(values.begin(), values.end());
  PngEncodeInput in;
  in.width = w;
  in.height = h;
  in.channels = channels;
  in.bits = bits;
  in.data8 = v8.data();
  in.data16 = v16.data();
  return png_encode(in);
}

// A 4x4 grey RGB JPEG.
std::vector<unsigned char> jpeg() {
  std::filesystem::path p = gltf_test::temp_dir() / "made.jpg";
  write_image(p.string(), Image(4, 4, 3, 0.5f));
  std::ifstream in(p, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

TEST(TexturePrecision, GltfKeepsEightAndSixteenBitImagesAsStored) {
  using namespace gltf_test;
  Bin bin;
  json doc = triangle_doc(bin);
  doc["images"] = json::array(
      {{{"uri", data_uri(png(2, 1, 4, 8, {255, 0, 0, 255, 0, 128, 255, 64}), "image/png")}},
       {{"uri", data_uri(png(2, 1, 1, 16, {0, 40000}), "image/png")}},
       {{"uri", data_uri(jpeg(), "image/jpeg")}}});
  doc["textures"] = json::array({{{"source", 0}}, {{"source", 1}}, {{"source", 2}}});
  doc["materials"] = json::array(
      {{{"pbrMetallicRoughness",
         {{"baseColorTexture", {{"index", 0}}}, {"metallicRoughnessTexture", {{"index", 1}}}}},
        {"emissiveTexture", {{"index", 0}}},
        {"normalTexture", {{"index", 2}}},
        {"occlusionTexture", {{"index", 0}}}}});
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  std::vector<std::string> warnings;
  SceneDesc s = load_gltf_scene(write_gltf(with_buffer(doc, bin)), quiet_options(&warnings));
  ASSERT_EQ(s.images.size(), 3u);
  EXPECT_EQ(s.images[0].pixels.type(), PixelType::U8);
  EXPECT_EQ(s.images[0].pixels.bytes(), 8u);
  EXPECT_EQ(s.images[0].pixels[5], 128.0f / 255.0f);
  EXPECT_EQ(s.images[1].pixels.type(), PixelType::U16);
  EXPECT_EQ(s.images[1].pixels[1], 40000.0f * (1.0f / 65535.0f));
  // A JPEG (the OpenImageIO plugin's decoder) stays 8-bit too.
  EXPECT_EQ(s.images[2].pixels.type(), PixelType::U8);
  EXPECT_EQ(s.images[2].pixels.bytes(), 4u * 4u * 3u);
  std::unique_ptr<Scene> scene = Scene::build(s);
  // Image 0 in sRGB (base colour, emissive) and linear (occlusion) slots,
  // image 1 in a linear one: every texture reads the description's buffer.
  ASSERT_TRUE(scene->texture(0, true) && scene->texture(0, false) && scene->texture(1, false));
  EXPECT_TRUE(scene->texture(0, true)->pixels().shares_buffer_with(s.images[0].pixels));
  EXPECT_TRUE(scene->texture(0, false)->pixels().shares_buffer_with(s.images[0].pixels));
  EXPECT_TRUE(scene->texture(1, false)->pixels().shares_buffer_with(s.images[1].pixels));
  TextureRef ref;
  ref.image = 0;
  ref.mag_filter = TextureFilter::Nearest;
  Vec4 right = scene->texture(0, true)->sample(ref, Vec2(0.75, 0.5), Vec2(0.0));
  EXPECT_EQ(right, Vec4(0.0, srgb_decode(128.0f / 255.0f), 1.0, 64.0f / 255.0f));
}

}  // namespace
}  // namespace lucent
