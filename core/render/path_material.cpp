// Physically based material evaluation at a hit (see path_material.h).
#include "core/render/path_material.h"

#include <algorithm>
#include <cmath>

namespace lucent {

PbrShading shade_pbr(const Scene& scene, const PbrMaterialDesc& m, const SurfacePoint& sp) {
  (void)scene;  // image textures are sampled through the scene (below)
  PbrShading s;
  Vec4 base = m.base_color * sp.color;
  double metallic = m.metallic, roughness = m.roughness;
  double transmission = m.transmission;
  Color emissive = m.emissive;
  Vec3 n = sp.normal;
  s.tangent = Vec3(sp.tangent);
  s.bsdf.base_color = Color(base);
  s.bsdf.metallic = std::clamp(metallic, 0.0, 1.0);
  s.bsdf.roughness = std::clamp(roughness, 0.0, 1.0);
  s.bsdf.transmission = std::clamp(transmission, 0.0, 1.0);
  s.bsdf.ior = m.ior >= 1.0 ? m.ior : 1.5;
  s.bsdf.specular = std::clamp(m.specular, 0.0, 1.0);
  s.volume = m.thickness > 0.0;
  s.bsdf.thin = !s.volume;
  if (s.volume && std::isfinite(m.attenuation_distance) && m.attenuation_distance > 0.0) {
    Color c = glm::clamp(m.attenuation_color, Color(1e-6), Color(1.0));
    s.sigma_a = -glm::log(c) / m.attenuation_distance;
  }
  s.emission = emissive * m.emissive_strength;
  s.double_sided = m.double_sided;
  s.normal = n;
  switch (m.alpha_mode) {
    case PbrMaterialDesc::AlphaMode::Opaque: s.alpha = 1.0; break;
    case PbrMaterialDesc::AlphaMode::Mask: s.alpha = base.a >= m.alpha_cutoff ? 1.0 : 0.0; break;
    case PbrMaterialDesc::AlphaMode::Blend: s.alpha = std::clamp(base.a, 0.0, 1.0); break;
  }
  return s;
}

PbrShading shade_pov_as_pbr(const SurfacePoint& sp) {
  PbrShading s;
  s.normal = sp.normal;
  const TextureNode& tex = sp.material->texture;
  const TextureLayer* layer = sp.material->single();
  if (!layer && !tex.layers().empty()) layer = &tex.layers().front();
  if (layer) {
    ColorFT c = layer->pigment.eval(sp.point);
    s.bsdf.base_color = glm::clamp(c.rgb * layer->finish.diffuse, Color(0.0), Color(1.0));
    s.emission = layer->finish.emission * c.rgb;
    s.alpha = std::clamp(1.0 - c.transmit - c.filter, 0.0, 1.0);
  }
  s.bsdf.metallic = 0.0;
  s.bsdf.roughness = 1.0;
  s.double_sided = true;
  return s;
}

}  // namespace lucent
