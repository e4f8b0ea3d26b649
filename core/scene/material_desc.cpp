// Walks over MaterialDesc's texture tree: the layer list, transforms that
// follow a texture into its pigments, normals and texture patterns, and a
// visitor over every pattern's parameters. See material_desc.h.
//
// POV-Ray fact (Transform_Textures): a plain layer's transform goes to its
// pigment and its normal; a patterned texture's goes to its own pattern only,
// because its entries are evaluated at the point in that pattern's space.
#include "core/scene/material_desc.h"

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
