// Image textures for glTF materials: an ImageDesc made ready for sampling,
// sampled with glTF's conventions: uv (0, 0) is the top-left corner of the
// image, KHR_texture_transform applied first, then the sampler's wrap modes
// (repeat, clamp to edge, mirrored repeat) per texel index as OpenGL does,
// and nearest or bilinear filtering.
//
// The texture shares the image's pixel buffer in its own precision (8-bit
// stays 8-bit, 16-bit 16-bit, float float) and turns the four texels a
// lookup reads into floats when sampled: integers through a table (v / max,
// sRGB-decoded in a colour slot), exactly the floats a float copy decoded
// once would hold, so sampling gives the same values bit for bit. Only a
// float image in an sRGB slot (the C ABI's pixels) gets a decoded copy of its
// own, since decoding floats per lookup would cost a pow per channel.
#pragma once

#include "core/math/types.h"
#include "core/desc/pbr_desc.h"

namespace lucent {

class ImageTexture {
 public:
  // `srgb`: the image holds sRGB-encoded colour (glTF baseColor and
  // emissive); its RGB reads decoded to linear, alpha as stored.
  // Grey images fill RGB from their one channel; a missing alpha is 1.
  // Throws lucent::Error when the size and the pixel data disagree.
  ImageTexture(const ImageDesc& image, bool srgb);

  // The filtered RGBA at the texture slot's uv set (uv0 = TEXCOORD_0,
  // uv1 = TEXCOORD_1, or the KHR_texture_transform override).
  // Magnification and minification both use `ref.mag_filter`: there is no
  // footprint (and no mipmap) to choose between them.
  Vec4 sample(const TextureRef& ref, const Vec2& uv0, const Vec2& uv1) const;

  // KHR_texture_transform: offset + R(rotation) * (scale * uv), with the
  // extension's rotation matrix (u' = cos u + sin v, v' = -sin u + cos v).
  static Vec2 transform_uv(const TextureRef& ref, const Vec2& uv);

  // Texel (x, y) after wrapping the indices (row 0 at the top).
  Vec4 texel(int x, int y, TextureWrap wrap_s, TextureWrap wrap_t) const;

  int width() const { return width_; }
  int height() const { return height_; }
  // The values sampled: the image's own buffer, except for a float image in
  // an sRGB slot (its decoded copy).
  const ImagePixels& pixels() const { return pixels_; }

 private:
  int width_ = 0, height_ = 0, channels_ = 0;
  ImagePixels pixels_;
  // Integer images: value -> float for the colour channels (sRGB-decoded in
  // an sRGB slot) and for alpha; null for a 16-bit linear or a float image.
  const float* color_table_ = nullptr;
  const float* alpha_table_ = nullptr;
};

}  // namespace lucent
