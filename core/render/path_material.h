// What the path tracer needs of a surface's material at one hit: the glTF
// BSDF's parameters after textures and vertex colours, the shading frame
// (with the normal map), the coverage (alpha) and the emitted radiance.
// Textures are sampled through the scene's image textures.
#pragma once

#include "core/bsdf/bsdf.h"
#include "core/scene/scene.h"

namespace lucent {

struct PbrShading {
  GltfBsdfParams bsdf;
  Vec3 normal{0.0, 0.0, 1.0};  // world shading normal (front side), unit
  Vec3 tangent{0.0};           // world tangent for the frame (zero: any)
  Color emission{0.0};         // radiance leaving the front side (and back when double-sided)
  double alpha = 1.0;          // coverage: 1 opaque; MASK gives 0 or 1; BLEND the fraction
  bool double_sided = false;
  bool volume = false;         // a KHR_materials_volume boundary (refracts, absorbs inside)
  Color sigma_a{0.0};          // absorption coefficient inside the volume (1/m)
};

// Evaluates a physically based material at `sp` (sp.material->pbr set).
PbrShading shade_pbr(const Scene& scene, const PbrMaterialDesc& m, const SurfacePoint& sp);

// The emitted radiance of a physically based material at `sp` (factor,
// strength and emissive texture; vertex colours do not tint emission).
Color emission_at(const Scene& scene, const PbrMaterialDesc& m, const SurfacePoint& sp);

// A physically based reading of a POV-Ray material (for --integrator path on
// scenes without glTF materials): the pigment at the hit as a rough
// Lambertian base colour scaled by `diffuse`, its filter/transmit as
// coverage, emission from `emission`.
PbrShading shade_pov_as_pbr(const SurfacePoint& sp);

}  // namespace lucent
