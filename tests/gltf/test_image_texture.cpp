// ImageTexture (core/materials): wrap modes, nearest and bilinear
// filtering, KHR_texture_transform, uv sets, sRGB decoding, grey images.
#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/image/image_io.h"
#include "core/materials/image_texture.h"

namespace lucent {
namespace {

// 4x2 RGB, value of texel (x, y) = (x, y, 10 * x + y) / 100.
ImageDesc ramp() {
  ImageDesc d;
  d.name = "ramp";
  d.width = 4;
  d.height = 2;
  d.channels = 3;
  std::vector<float> px;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      px.insert(px.end(), {x / 100.0f, y / 100.0f, (10 * x + y) / 100.0f});
  d.pixels = std::move(px);
  return d;
}

TextureRef nearest(TextureWrap s, TextureWrap t) {
  TextureRef r;
  r.image = 0;
  r.wrap_s = s;
  r.wrap_t = t;
  r.mag_filter = r.min_filter = TextureFilter::Nearest;
  return r;
}

double x_of(const ImageTexture& tex, const TextureRef& r, double u) {
  return tex.sample(r, Vec2(u, 0.25), Vec2(0.0)).x * 100.0;
}

TEST(ImageTexture, TopLeftIsUvOrigin) {
  ImageTexture tex(ramp(), false);
  TextureRef r = nearest(TextureWrap::Repeat, TextureWrap::Repeat);
  Vec4 a = tex.sample(r, Vec2(0.1, 0.1), Vec2(0.0));  // texel (0, 0), row 0 = top
  EXPECT_NEAR(a.z * 100, 0.0, 1e-5);
  Vec4 b = tex.sample(r, Vec2(0.9, 0.9), Vec2(0.0));  // texel (3, 1)
  EXPECT_NEAR(b.z * 100, 31.0, 1e-5);
  EXPECT_EQ(b.w, 1.0);  // no alpha channel: 1
}

TEST(ImageTexture, WrapModes) {
  ImageTexture tex(ramp(), false);
  TextureRef rep = nearest(TextureWrap::Repeat, TextureWrap::Repeat);
  TextureRef clamp = nearest(TextureWrap::ClampToEdge, TextureWrap::Repeat);
  TextureRef mirror = nearest(TextureWrap::MirroredRepeat, TextureWrap::Repeat);
  // u = 1.3 -> texel 5.2: repeat 1, clamp 3, mirrored (period 8: 5 -> 2).
  EXPECT_NEAR(x_of(tex, rep, 1.3), 1.0, 1e-5);
  EXPECT_NEAR(x_of(tex, clamp, 1.3), 3.0, 1e-5);
  EXPECT_NEAR(x_of(tex, mirror, 1.3), 2.0, 1e-5);
  // u = -0.1 -> texel -0.4 (index -1): repeat 3, clamp 0, mirrored 0.
  EXPECT_NEAR(x_of(tex, rep, -0.1), 3.0, 1e-5);
  EXPECT_NEAR(x_of(tex, clamp, -0.1), 0.0, 1e-5);
  EXPECT_NEAR(x_of(tex, mirror, -0.1), 0.0, 1e-5);
  // u = -0.3 -> index -2: mirrored 1. Far away: still well defined.
  EXPECT_NEAR(x_of(tex, mirror, -0.3), 1.0, 1e-5);
  EXPECT_NEAR(x_of(tex, clamp, 1e12), 3.0, 1e-5);
  EXPECT_NEAR(x_of(tex, rep, 1e6 + 0.1), 0.0, 1e-3);
}

TEST(ImageTexture, BilinearFiltering) {
  ImageTexture tex(ramp(), false);
  TextureRef r = nearest(TextureWrap::ClampToEdge, TextureWrap::ClampToEdge);
  r.mag_filter = TextureFilter::Linear;
  // u = 0.25 is between texel centres 0.5 and 1.5 (x = 1.0): halfway.
  EXPECT_NEAR(x_of(tex, r, 0.25), 0.5, 1e-5);
  EXPECT_NEAR(x_of(tex, r, 0.125), 0.0, 1e-5);    // texel 0's centre
  EXPECT_NEAR(x_of(tex, r, 0.3125), 0.75, 1e-5);  // x = 1.25
  // Vertically: v = 0.5 is halfway between rows 0 and 1.
  Vec4 m = tex.sample(r, Vec2(0.125, 0.5), Vec2(0.0));
  EXPECT_NEAR(m.y * 100, 0.5, 1e-5);
  // Repeat blends the last texel with the first across the edge.
  r.wrap_s = TextureWrap::Repeat;
  EXPECT_NEAR(x_of(tex, r, 0.0), 1.5, 1e-5);  // (3 + 0) / 2
}

TEST(ImageTexture, TextureTransformAndUvSets) {
  TextureRef r;
  r.offset = {0.5, 0.25};
  r.scale = {2.0, 3.0};
  Vec2 a = ImageTexture::transform_uv(r, Vec2(1.0, 1.0));
  EXPECT_NEAR(a.x, 2.5, 1e-12);
  EXPECT_NEAR(a.y, 3.25, 1e-12);
  r = TextureRef();
  r.rotation = kPi / 2.0;
  Vec2 b =
      ImageTexture::transform_uv(r, Vec2(1.0, 0.0));  // u' = cos u + sin v, v' = -sin u + cos v
  EXPECT_NEAR(b.x, 0.0, 1e-12);
  EXPECT_NEAR(b.y, -1.0, 1e-12);
  // Order: scale, then rotate, then offset.
  r.scale = {2.0, 1.0};
  r.offset = {1.0, 0.0};
  Vec2 c = ImageTexture::transform_uv(r, Vec2(1.0, 0.0));
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, -2.0, 1e-12);

  ImageTexture tex(ramp(), false);
  TextureRef n = nearest(TextureWrap::Repeat, TextureWrap::Repeat);
  n.offset = {0.5, 0.0};
  EXPECT_NEAR(x_of(tex, n, 0.1), 2.0, 1e-5);  // 0.6 -> texel 2
  n.texcoord = 1;                             // reads uv1, not uv0
  EXPECT_NEAR(tex.sample(n, Vec2(0.1, 0.1), Vec2(0.3, 0.1)).x * 100, 3.0, 1e-5);
}

TEST(ImageTexture, SrgbDecodedOnceAlphaKept) {
  ImageDesc d;
  d.width = 1;
  d.height = 1;
  d.channels = 4;
  d.pixels = {0.5f, 0.04f, 1.0f, 0.5f};
  ImageTexture lin(d, false), srgb(d, true);
  TextureRef r = nearest(TextureWrap::Repeat, TextureWrap::Repeat);
  Vec4 a = lin.sample(r, Vec2(0.5), Vec2(0.0)), b = srgb.sample(r, Vec2(0.5), Vec2(0.0));
  EXPECT_FLOAT_EQ(float(a.x), 0.5f);
  EXPECT_NEAR(b.x, 0.2140411, 1e-6);     // ((0.5 + 0.055) / 1.055)^2.4
  EXPECT_NEAR(b.y, 0.04 / 12.92, 1e-7);  // the linear segment
  EXPECT_NEAR(b.z, 1.0, 1e-6);
  EXPECT_FLOAT_EQ(float(b.w), 0.5f);  // alpha is linear
}

TEST(ImageTexture, GreyAndGreyAlphaImages) {
  ImageDesc g;
  g.width = 1;
  g.height = 1;
  g.channels = 2;
  g.pixels = {0.25f, 0.75f};
  ImageTexture tex(g, false);
  Vec4 v = tex.sample(nearest(TextureWrap::Repeat, TextureWrap::Repeat), Vec2(0.5), Vec2(0.0));
  EXPECT_EQ(v, Vec4(0.25, 0.25, 0.25, 0.75));
  g.pixels = {0.25f};
  EXPECT_THROW(ImageTexture(g, false), Error);  // size and channels disagree
}

}  // namespace
}  // namespace lucent
