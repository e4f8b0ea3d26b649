// Walks over MaterialDesc's texture tree: the layer list, transforms that
// follow a texture into its pigments, normals and texture patterns, and a
// visitor over every pattern's parameters. See material_desc.h.
//
// POV-Ray fact (Transform_Textures): a plain layer's transform goes to its
// pigment and its normal; a patterned texture's goes to its own pattern only,
// because its entries are evaluated at the point in that pattern's space.
#include "core/desc/material_desc.h"

#include <algorithm>

namespace lucent {

namespace {

void transform_pigment(PigmentDesc& p, const Transform& t) { p.transform = p.transform.then(t); }

void visit_pigment(PigmentDesc& p, const std::function<void(PatternParams&)>& f) {
  f(p.params);
  for (PigmentMapEntry& e : p.map) {
    if (!e.pigment) continue;
    auto copy = std::make_shared<PigmentDesc>(*e.pigment);
    visit_pigment(*copy, f);
    e.pigment = copy;
  }
}

void visit_normal(std::shared_ptr<NormalDesc>& n, const std::function<void(PatternParams&)>& f) {
  if (!n) return;
  n = std::make_shared<NormalDesc>(*n);
  f(n->params);
  for (NormalMapEntry& e : n->map) visit_normal(e.normal, f);
}

void visit_texture(TextureDesc& tex, const std::function<void(PatternParams&)>& f) {
  visit_pigment(tex.pigment, f);
  visit_normal(tex.normal, f);
  f(tex.params);
  for (TextureMapEntry& e : tex.map)
    for (TextureDesc& l : e.layers) visit_texture(l, f);
}

}  // namespace

std::vector<TextureDesc> texture_layers(const MaterialDesc& m) {
  if (!m.layers.empty()) return m.layers;
  TextureDesc t;
  t.pigment = m.pigment;
  t.finish = m.finish;
  t.normal = m.normal;
  t.loc = m.loc;
  return {t};
}

void transform_normal(std::shared_ptr<NormalDesc>& n, const Transform& t) {
  if (!n) return;
  n = std::make_shared<NormalDesc>(*n);
  n->transform = n->transform.then(t);
}

void transform_texture(TextureDesc& tex, const Transform& t) {
  if (tex.pattern != PatternKind::Solid) {
    tex.transform = tex.transform.then(t);
    return;
  }
  transform_pigment(tex.pigment, t);
  transform_normal(tex.normal, t);
}

void transform_material(MaterialDesc& m, const Transform& t) {
  transform_pigment(m.pigment, t);
  transform_normal(m.normal, t);
  for (TextureDesc& l : m.layers) transform_texture(l, t);
}

void for_each_pattern_params(MaterialDesc& m, const std::function<void(PatternParams&)>& f) {
  visit_pigment(m.pigment, f);
  visit_normal(m.normal, f);
  for (TextureDesc& l : m.layers) visit_texture(l, f);
}

}  // namespace lucent

namespace lucent {

MaterialDesc whitted_stand_in(const PbrMaterialDesc& p) {
  MaterialDesc m;
  Color base(p.base_color);
  double metal = std::clamp(p.metallic, 0.0, 1.0);
  double opacity = p.alpha_mode == PbrMaterialDesc::AlphaMode::Opaque ? 1.0 : p.base_color.a;
  m.pigment = PigmentDesc::solid(base, 0.0, std::clamp(1.0 - opacity, 0.0, 1.0));
  m.finish.ambient = Color(0.0);
  m.finish.emission = p.emission();
  m.finish.diffuse = (1.0 - metal) * (1.0 - p.transmission);
  double smooth = std::clamp(1.0 - p.roughness, 0.0, 1.0);
  Color mirror = metal * base + (1.0 - metal) * Color(0.04);
  m.finish.reflection_min = m.finish.reflection_max = mirror * (smooth * smooth);
  m.finish.specular = 0.5 * smooth;
  m.finish.roughness = std::max(0.001, p.roughness * p.roughness);
  m.loc = p.loc;
  return m;
}

}  // namespace lucent
