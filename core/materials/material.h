// Material: the render-ready POV-Ray material (pigment, finish, interior),
// with the finish's derived values precomputed once at build time.
#pragma once

#include "core/materials/pigment.h"
#include "core/scene/material_desc.h"

namespace lucent {

struct Material {
  explicit Material(const MaterialDesc& d)
      : pigment(d.pigment), finish(d.finish), interior(d.interior),
        specular_exponent(d.finish.roughness > 0.0 ? 1.0 / d.finish.roughness : 1e12),
        has_highlights(d.finish.phong > 0.0 || d.finish.specular > 0.0),
        lit(d.finish.diffuse != 0.0 || d.finish.diffuse_back != 0.0 || has_highlights) {}

  Pigment pigment;
  FinishDesc finish;
  InteriorDesc interior;
  double specular_exponent;  // POV-Ray stores 1/roughness
  bool has_highlights;
  bool lit;  // needs light sources at all
  // Needs surface uv coordinates (uv-mapped patterns and image maps, still to
  // come); surface() skips computing them otherwise.
  bool uses_uv = false;
};

}  // namespace lucent
