// Material: the render-ready POV-Ray material: its texture tree (plain
// layers, normals, patterned textures) and its interior. A material whose
// texture is one plain layer exposes it as `single()`, the integrator's fast
// path.
#pragma once

#include "core/materials/texture.h"
#include "core/desc/material_desc.h"

namespace lucent {

struct Material {
  // A physically based material keeps its description for the path tracer
  // and gets a POV-Ray stand-in texture for the Whitted integrator.
  explicit Material(const MaterialDesc& d)
      : texture(texture_layers(d.pbr ? whitted_stand_in(*d.pbr) : d)),
        interior(d.interior),
        pbr(d.pbr) {}

  // The only layer of a plain single-layer texture; null otherwise.
  const TextureLayer* single() const {
    return !texture.patterned() && texture.layers().size() == 1 ? &texture.layers()[0] : nullptr;
  }
  bool opaque() const { return texture.opaque(); }

  TextureNode texture;
  InteriorDesc interior;
  std::shared_ptr<const PbrMaterialDesc> pbr;
  // Needs surface uv coordinates (uv-mapped patterns and image maps, still to
  // come); surface() skips computing them otherwise.
  bool uses_uv = false;
};

}  // namespace lucent
