// Image: a plain interleaved float raster, the currency of the image layer.
// Writers take linear values; readers return values as stored (normalised to
// 0..1 for integer formats). Row 0 is the top row, as in Film and POV-Ray.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/base/error.h"

namespace lucent {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 4;           // 1 (gray), 3 (RGB) or 4 (RGBA) in practice
  std::vector<float> pixels;  // width * height * channels values, row-major, interleaved

  Image() = default;

  // A width x height image with every value set to `fill` (alpha included).
  Image(int w, int h, int c = 4, float fill = 0.0f) : width(w), height(h), channels(c) {
    if (w < 0 || h < 0 || c < 1)
      throw Error("bad image size " + std::to_string(w) + "x" + std::to_string(h) + "x" +
                  std::to_string(c));
    pixels.assign(size_t(w) * size_t(h) * size_t(c), fill);
  }

  // Copies `w * h * c` interleaved floats (e.g. a Film's glm::vec4 pixels, c = 4).
  static Image from_interleaved(int w, int h, int c, const float* data) {
    Image img(w, h, c);
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = data[i];
    return img;
  }

  bool empty() const { return width == 0 || height == 0; }
  size_t pixel_count() const { return size_t(width) * size_t(height); }
  size_t value_count() const { return pixels.size(); }
  bool has_alpha() const { return channels == 2 || channels == 4; }
  bool same_size(const Image& o) const { return width == o.width && height == o.height; }
  std::string size_str() const { return std::to_string(width) + "x" + std::to_string(height); }

  // Index of channel `c` of pixel (x, y) in `pixels`; no bounds check.
  size_t index(int x, int y, int c = 0) const {
    return (size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(c);
  }
  float& at(int x, int y, int c) { return pixels[index(x, y, c)]; }
  float at(int x, int y, int c) const { return pixels[index(x, y, c)]; }
  float* pixel(int x, int y) { return pixels.data() + index(x, y); }
  const float* pixel(int x, int y) const { return pixels.data() + index(x, y); }

  // Sets the channels of (x, y) that exist; for 1 or 2 channels `r` is the gray value.
  void set(int x, int y, float r, float g, float b, float a = 1.0f) {
    float* p = pixel(x, y);
    if (channels >= 3) {
      p[0] = r;
      p[1] = g;
      p[2] = b;
      if (channels >= 4) p[3] = a;
    } else {
      p[0] = r;
      if (channels == 2) p[1] = a;
    }
  }

  // Channel `c` (0 = R, 1 = G, 2 = B, 3 = A) as an RGBA view: gray images answer
  // their gray value for R, G and B; a missing alpha reads as 1.
  float rgba(int x, int y, int c) const {
    const float* p = pixel(x, y);
    switch (channels) {
      case 1:
        return c < 3 ? p[0] : 1.0f;
      case 2:
        return c < 3 ? p[0] : p[1];
      case 3:
        return c < 3 ? p[c] : 1.0f;
      default:
        return p[c];
    }
  }

  // The same picture with exactly four channels (RGBA).
  Image to_rgba() const {
    if (channels == 4) return *this;
    Image out(width, height, 4);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        for (int c = 0; c < 4; ++c) out.at(x, y, c) = rgba(x, y, c);
    return out;
  }
};

}  // namespace lucent
