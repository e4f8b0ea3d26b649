// ImageTexture: glTF image texture sampling (see image_texture.h).
#include "core/materials/image_texture.h"

#include <algorithm>
#include <cmath>
#include <vector>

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

// Whether channel k of a c-channel image is alpha (grey + alpha, RGBA).
bool is_alpha(int k, int c) {
  return (c == 2 && k == 1) || (c >= 4 && k == 3);
}

// value -> float tables, each the float a normalised copy held before:
// v * (1 / max) in single precision, then sRGB-decoded for colour slots.
const float* linear8_table() {
  static const std::vector<float> table = [] {
    std::vector<float> t(256);
    for (int i = 0; i < 256; ++i) t[size_t(i)] = float(i) * (1.0f / 255.0f);
    return t;
  }();
  return table.data();
}

const float* srgb8_table() {
  static const std::vector<float> table = [] {
    std::vector<float> t(256);
    for (int i = 0; i < 256; ++i) t[size_t(i)] = srgb_decode(float(i) * (1.0f / 255.0f));
    return t;
  }();
  return table.data();
}

// 256 KiB, built the first time a 16-bit image fills a colour slot.
const float* srgb16_table() {
  static const std::vector<float> table = [] {
    std::vector<float> t(65536);
    for (int i = 0; i < 65536; ++i) t[size_t(i)] = srgb_decode(float(i) * (1.0f / 65535.0f));
    return t;
  }();
  return table.data();
}

// A float image's values with the colour channels sRGB-decoded (alpha and
// any channel after the fourth as stored).
ImagePixels srgb_decoded(const float* values, size_t count, int c) {
  std::vector<float> out(values, values + count);
  for (size_t i = 0; i < count; ++i) {
    int k = int(i % size_t(c));
    if (k < 3 && !is_alpha(k, c)) out[i] = srgb_decode(out[i]);
  }
  return ImagePixels(std::move(out));
}

}  // namespace

ImageTexture::ImageTexture(const ImageDesc& image, bool srgb)
    : width_(image.width), height_(image.height), channels_(image.channels), pixels_(image.pixels) {
  const int c = channels_;
  if (width_ <= 0 || height_ <= 0 || c <= 0 ||
      pixels_.size() != size_t(width_) * size_t(height_) * size_t(c))
    throw Error(image.loc, "image '" + image.name + "' has an inconsistent size");
  switch (pixels_.type()) {
    case PixelType::U8:
      color_table_ = srgb ? srgb8_table() : linear8_table();
      alpha_table_ = linear8_table();
      break;
    case PixelType::U16:
      if (srgb) color_table_ = srgb16_table();
      break;
    case PixelType::F32:
      if (srgb) pixels_ = srgb_decoded(pixels_.f32(), pixels_.size(), c);
      break;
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
  const size_t first = (size_t(iy) * size_t(width_) + size_t(ix)) * size_t(channels_);
  const int c = channels_;
  // The value of channel k, as a float in the slot's colour space.
  float v[4];
  switch (pixels_.type()) {
    case PixelType::U8: {
      const uint8_t* p = pixels_.u8() + first;
      for (int k = 0; k < std::min(c, 4); ++k)
        v[k] = (is_alpha(k, c) ? alpha_table_ : color_table_)[p[k]];
      break;
    }
    case PixelType::U16: {
      const uint16_t* p = pixels_.u16() + first;
      for (int k = 0; k < std::min(c, 4); ++k)
        v[k] =
            color_table_ && !is_alpha(k, c) ? color_table_[p[k]] : float(p[k]) * (1.0f / 65535.0f);
      break;
    }
    case PixelType::F32:
    default: {
      const float* p = pixels_.f32() + first;
      for (int k = 0; k < std::min(c, 4); ++k) v[k] = p[k];
      break;
    }
  }
  if (c < 3) return Vec4(v[0], v[0], v[0], c == 2 ? v[1] : 1.0f);
  return Vec4(v[0], v[1], v[2], c >= 4 ? v[3] : 1.0f);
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
