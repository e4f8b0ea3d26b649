// Image textures for glTF materials: an ImageDesc made ready for sampling
// (RGBA floats, sRGB decoded once when the slot is a colour one), sampled
// with glTF's conventions: uv (0, 0) is the top-left corner of the image,
// KHR_texture_transform applied first, then the sampler's wrap modes
// (repeat, clamp to edge, mirrored repeat) per texel index as OpenGL does,
// and nearest or bilinear filtering.
#pragma once

#include <vector>

#include <glm/vec4.hpp>

#include "core/math/types.h"
#include "core/desc/pbr_desc.h"

namespace lucent {

class ImageTexture {
 public:
  // `srgb`: the image holds sRGB-encoded colour (glTF baseColor and
  // emissive); its RGB is decoded to linear here, alpha stays as stored.
  // Grey images fill RGB from their one channel; a missing alpha is 1.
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

 private:
  int width_ = 0, height_ = 0;
  std::vector<glm::vec4> texels_;
};

}  // namespace lucent
