// ImageTexture: glTF image texture sampling (see image_texture.h).
#include "core/materials/image_texture.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/image/image_io.h"

namespace lucent {

namespace {

int wrap_index(int i, int n, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::ClampToEdge:
      return i < 0 ? 0 : (i >= n ? n - 1 : i);
    case TextureWrap::MirroredRepeat: {
      int period = 2 * n;
      int m = ((i % period) + period) % period;
      return m < n ? m : period - 1 - m;
    }
    case TextureWrap::Repeat:
    default:
      return ((i % n) + n) % n;
  }
}

// Keeps a texel coordinate within int range without changing what it wraps
// to: clamping only needs [-1, n + 1]; the repeating modes have period 2n.
double fold(double x, int n, TextureWrap wrap) {
  if (wrap == TextureWrap::ClampToEdge) return std::clamp(x, -1.0, n + 1.0);
  const double limit = double(1 << 30);
  return std::abs(x) < limit ? x : std::fmod(x, 2.0 * n);
}

}  // namespace

ImageTexture::ImageTexture(const ImageDesc& image, bool srgb)
    : width_(image.width), height_(image.height) {
  int c = image.channels;
  if (width_ <= 0 || height_ <= 0 || c <= 0 ||
      image.pixels.size() != size_t(width_) * size_t(height_) * size_t(c))
    throw Error(image.loc, "image '" + image.name + "' has an inconsistent size");
  texels_.resize(size_t(width_) * size_t(height_));
  for (size_t i = 0; i < texels_.size(); ++i) {
    const float* p = image.pixels.data() + i * size_t(c);
    glm::vec4 t;
    if (c < 3)
      t = {p[0], p[0], p[0], c == 2 ? p[1] : 1.0f};
    else
      t = {p[0], p[1], p[2], c >= 4 ? p[3] : 1.0f};
    if (srgb) t = {srgb_decode(t.r), srgb_decode(t.g), srgb_decode(t.b), t.a};
    texels_[i] = t;
  }
}

Vec2 ImageTexture::transform_uv(const TextureRef& ref, const Vec2& uv) {
  Vec2 s = uv * ref.scale;
  if (ref.rotation != 0.0) {
    double c = std::cos(ref.rotation), sn = std::sin(ref.rotation);
    s = {c * s.x + sn * s.y, -sn * s.x + c * s.y};
  }
  return s + ref.offset;
}

Vec4 ImageTexture::texel(int x, int y, TextureWrap wrap_s, TextureWrap wrap_t) const {
  int ix = wrap_index(x, width_, wrap_s), iy = wrap_index(y, height_, wrap_t);
  return Vec4(texels_[size_t(iy) * size_t(width_) + size_t(ix)]);
}

Vec4 ImageTexture::sample(const TextureRef& ref, const Vec2& uv0, const Vec2& uv1) const {
  Vec2 uv = transform_uv(ref, ref.texcoord == 1 ? uv1 : uv0);
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) uv = Vec2(0.0);
  double x = fold(uv.x * width_, width_, ref.wrap_s), y = fold(uv.y * height_, height_, ref.wrap_t);
  if (ref.mag_filter == TextureFilter::Nearest)
    return texel(int(std::floor(x)), int(std::floor(y)), ref.wrap_s, ref.wrap_t);
  // Bilinear between the four texel centres around (x, y).
  x -= 0.5;
  y -= 0.5;
  double fx0 = std::floor(x), fy0 = std::floor(y);
  double ax = x - fx0, ay = y - fy0;
  int x0 = int(fx0), y0 = int(fy0);
  Vec4 a = texel(x0, y0, ref.wrap_s, ref.wrap_t), b = texel(x0 + 1, y0, ref.wrap_s, ref.wrap_t);
  Vec4 c = texel(x0, y0 + 1, ref.wrap_s, ref.wrap_t),
       d = texel(x0 + 1, y0 + 1, ref.wrap_s, ref.wrap_t);
  return (a * (1.0 - ax) + b * ax) * (1.0 - ay) + (c * (1.0 - ax) + d * ax) * ay;
}

}  // namespace lucent
