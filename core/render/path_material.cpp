// Physically based material evaluation at a hit (see path_material.h).
#include "core/render/path_material.h"

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {

// The slot's texel at the hit, or `fallback` when the slot is empty.
Vec4 lookup(const Scene& scene, const TextureRef& ref, bool srgb, const SurfacePoint& sp,
            const Vec4& fallback = Vec4(1.0)) {
  if (!ref.present()) return fallback;
  const ImageTexture* t = scene.texture(ref.image, srgb);
  return t ? t->sample(ref, sp.uv, sp.uv1) : fallback;
}

// glTF's normal texture: a tangent-space normal in [0, 1]^3 -> [-1, 1]^3,
// x and y scaled by the slot's strength, taken to world by (T, B, N) with
// B = sign * N x T.
Vec3 mapped_normal(const Scene& scene, const TextureRef& ref, const SurfacePoint& sp) {
  Vec3 n = sp.normal;
  if (!ref.present() || sp.tangent.w == 0.0) return n;
  Vec4 c = lookup(scene, ref, false, sp);
  Vec3 tn(2.0 * c.x - 1.0, 2.0 * c.y - 1.0, 2.0 * c.z - 1.0);
  tn.x *= ref.strength;
  tn.y *= ref.strength;
  Vec3 t = Vec3(sp.tangent);
  t = t - n * glm::dot(n, t);
  double len = glm::length(t);
  if (!(len > 1e-12)) return n;
  t /= len;
  Vec3 b = glm::cross(n, t) * sp.tangent.w;
  Vec3 m = t * tn.x + b * tn.y + n * tn.z;
  double ml = glm::length(m);
  return ml > 1e-12 && is_finite(m) ? m / ml : n;
}

}  // namespace

Color emission_at(const Scene& scene, const PbrMaterialDesc& m, const SurfacePoint& sp) {
  Color e = m.emission();
  if (m.emissive_tex.present()) e *= Color(lookup(scene, m.emissive_tex, true, sp));
  return e;
}

PbrShading shade_pbr(const Scene& scene, const PbrMaterialDesc& m, const SurfacePoint& sp) {
  PbrShading s;
  Vec4 base = m.base_color * sp.color * lookup(scene, m.base_color_tex, true, sp);
  Vec4 mr = lookup(scene, m.metallic_roughness_tex, false, sp);
  double metallic = m.metallic * mr.b, roughness = m.roughness * mr.g;
  double transmission = m.transmission * lookup(scene, m.transmission_tex, false, sp).r;
  s.normal = mapped_normal(scene, m.normal_tex, sp);
  s.tangent = Vec3(sp.tangent);
  s.bsdf.base_color = glm::max(Color(base), Color(0.0));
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
  s.emission = emission_at(scene, m, sp);
  s.double_sided = m.double_sided;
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
