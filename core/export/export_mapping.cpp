// POV-Ray materials and lights mapped to their nearest physically based
// equivalents; the formulas and their reasons are at the top of
// export_mapping.h.
#include "core/export/export_mapping.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/materials/pattern_table.h"

namespace lucent {

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The colour of a pigment that uses its pattern's default map (the pattern
// table's export average).
ColorFT default_map_average(PatternKind k) {
  ColorFT c;
  c.rgb = pattern_info(k).export_average;
  return c;
}

// The layer whose pigment shows: the topmost mostly opaque one (else the bottom one).
const TextureDesc* visible_layer(const std::vector<TextureDesc>& layers) {
  for (auto it = layers.rbegin(); it != layers.rend(); ++it) {
    bool patterned = false;
    ColorFT c = average_pigment(it->pigment, patterned);
    if (c.filter + c.transmit < 0.5) return &*it;
  }
  return layers.empty() ? nullptr : &layers.front();
}

// Phong or Blinn exponent to GGX perceptual roughness (alpha^2 = 2 / (p + 2)).
double roughness_from_exponent(double p) { return std::pow(2.0 / (std::max(p, 0.0) + 2.0), 0.25); }

}  // namespace

ColorFT average_pigment(const PigmentDesc& p, bool& patterned) {
  if (p.pattern == PatternKind::Solid) return p.color;
  patterned = true;
  if (p.map.empty()) return default_map_average(p.pattern);
  ColorFT sum;
  int n = 0;
  for (const PigmentMapEntry& e : p.map) {
    if (!e.pigment) continue;
    ColorFT c = average_pigment(*e.pigment, patterned);
    sum.rgb += c.rgb;
    sum.filter += c.filter;
    sum.transmit += c.transmit;
    ++n;
  }
  if (n == 0) return default_map_average(p.pattern);
  sum.rgb /= double(n);
  sum.filter /= n;
  sum.transmit /= n;
  return sum;
}

MappedMaterial map_material(const MaterialDesc& m, const GlobalSettings& globals) {
  MappedMaterial out;
  if (m.pbr) {
    out.pbr = *m.pbr;
    for (TextureRef* t : {&out.pbr.base_color_tex, &out.pbr.metallic_roughness_tex, &out.pbr.normal_tex,
                          &out.pbr.occlusion_tex, &out.pbr.emissive_tex, &out.pbr.transmission_tex})
      if (t->present()) {
        out.exact = false;
        out.notes.push_back("its image textures are not exported");
        *t = TextureRef{};
      }
    std::sort(out.notes.begin(), out.notes.end());
    out.notes.erase(std::unique(out.notes.begin(), out.notes.end()), out.notes.end());
    return out;
  }
  auto note = [&](const std::string& s) {
    out.exact = false;
    out.notes.push_back(s);
  };
  std::vector<TextureDesc> layers = texture_layers(m);
  const TextureDesc* tex = visible_layer(layers);
  if (layers.size() > 1) note("layered texture: one layer's pigment and finish used");
  while (tex && tex->pattern != PatternKind::Solid) {  // a texture_map: its first entry
    note("patterned texture: its first entry used");
    const TextureDesc* next = nullptr;
    for (const TextureMapEntry& e : tex->map)
      if (!e.layers.empty()) {
        next = visible_layer(e.layers);
        break;
      }
    if (!next) break;
    tex = next;
  }
  TextureDesc plain;
  if (!tex) tex = &plain;
  const FinishDesc& f = tex->finish;
  bool patterned = false;
  ColorFT c = average_pigment(tex->pigment, patterned);
  if (patterned) note("patterned pigment: its average colour used");
  if (tex->normal) note("normal perturbation dropped");

  PbrMaterialDesc& p = out.pbr;
  p.base_color = Vec4(glm::clamp(c.rgb, Color(0.0), Color(1.0)), 1.0);
  p.metallic = 0.0;
  p.double_sided = true;  // POV-Ray surfaces have two sides
  p.emissive = Color(0.0);
  p.emissive_strength = 1.0;

  // Highlights: roughness from the sharper of phong and specular.
  double refl = std::max(max_component(f.reflection_max), max_component(f.reflection_min));
  bool highlight = f.phong > 0.0 || f.specular > 0.0;
  if (highlight) {
    double exponent = f.phong > 0.0 ? f.phong_size : 0.0;
    if (f.specular > 0.0 && f.roughness > 0.0) exponent = std::max(exponent, 1.0 / f.roughness);
    p.roughness = roughness_from_exponent(exponent);
    p.specular = 1.0;
    note("highlight (phong " + fmt(f.phong) + ", specular " + fmt(f.specular) + ") as roughness " +
         fmt(p.roughness));
  } else {
    p.roughness = 1.0;
    p.specular = 0.0;  // POV-Ray's plain diffuse: Lambertian
  }
  if (f.metallic > 0.0) {
    p.metallic = std::clamp(f.metallic, 0.0, 1.0);
    note("metallic " + fmt(f.metallic) + " as metallic " + fmt(p.metallic));
  }
  if (refl > 0.0) {
    p.roughness = 0.0;
    p.specular = 1.0;
    if (f.metallic <= 0.0 && f.reflection_metallic <= 0.0) {
      p.metallic = std::clamp(refl, 0.0, 1.0);
      note("untinted reflection " + fmt(refl) + " as metallic " + fmt(p.metallic));
    } else {
      p.metallic = std::max(p.metallic, std::clamp(refl, 0.0, 1.0));
      note("tinted reflection " + fmt(refl) + " as metallic " + fmt(p.metallic));
    }
  }
  double clear = std::clamp(c.filter + c.transmit, 0.0, 1.0);
  if (clear > 0.0) {
    if (m.interior.ior > 1.0 + 1e-6) {
      p.transmission = clear;
      p.ior = m.interior.ior;
      p.roughness = 0.0;
      p.specular = 1.0;
      note("filter/transmit " + fmt(clear) + " with ior " + fmt(p.ior) + " as transmission");
    } else {
      p.alpha_mode = PbrMaterialDesc::AlphaMode::Blend;
      p.base_color.a = 1.0 - clear;
      note("filter/transmit " + fmt(clear) + " without refraction as alpha " + fmt(p.base_color.a));
    }
  } else {
    p.ior = m.interior.ior > 1.0 ? m.interior.ior : 1.5;
  }
  Color glow = f.emission;
  if (max_component(f.ambient) > kAmbientAsEmission) {
    glow += c.rgb * f.ambient * globals.ambient_light;
    note("ambient " + fmt(max_component(f.ambient)) + " read as emission");
  } else if (max_component(f.emission) > 0.0) {
    note("finish emission as emission");
  }
  p.emissive = glow;
  if (std::abs(f.diffuse - kPovDefaultDiffuse) > 1e-6 && f.diffuse > 0.0)
    note("diffuse " + fmt(f.diffuse) + " not mapped (lights assume POV-Ray's default 0.6)");
  return out;
}

PhysicalLightDesc map_light(const LightDesc& l, double d, std::vector<std::string>& notes) {
  PhysicalLightDesc p;
  p.position = l.position;
  p.loc = l.loc;
  p.radius = 0.0;
  d = std::max(d, 1e-6);
  double fade = 1.0;
  if (l.fade_distance > 0.0 && l.fade_power > 0.0)
    fade = 2.0 / (1.0 + std::pow(d / l.fade_distance, l.fade_power));
  Color scale = l.color * (kPovDefaultDiffuse * kPi);
  Vec3 axis = l.point_at - l.position;
  Vec3 dir = glm::length(axis) > 0.0 ? glm::normalize(axis) : Vec3(0.0, -1.0, 0.0);
  switch (l.kind) {
    case LightDesc::Kind::Parallel:
      p.kind = PhysicalLightDesc::Kind::Directional;
      p.direction = dir;
      p.intensity = scale;
      break;
    case LightDesc::Kind::Spot:
      p.kind = PhysicalLightDesc::Kind::Spot;
      p.direction = dir;
      p.intensity = scale * (d * d * fade);
      p.inner_cone = std::clamp(l.radius, 0.0, 90.0) * kPi / 180.0;
      p.outer_cone = std::clamp(std::max(l.falloff, l.radius), 0.0, 90.0) * kPi / 180.0;
      if (l.tightness > 0.0) notes.push_back("spot tightness " + fmt(l.tightness) + " not mapped");
      break;
    case LightDesc::Kind::Point:
      p.kind = PhysicalLightDesc::Kind::Point;
      p.intensity = scale * (d * d * fade);
      break;
  }
  if (l.area) {
    p.radius = 0.5 * std::max(glm::length(l.axis1), glm::length(l.axis2));
    notes.push_back("area light as a sphere light of radius " + fmt(p.radius));
  }
  if (l.shadowless) notes.push_back("shadowless light casts shadows");
  notes.push_back("colour converted at reference distance " + fmt(d));
  return p;
}

}  // namespace lucent
