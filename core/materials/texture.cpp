// Texture tree evaluation; see texture.h.
//
// POV-Ray facts (texture.cpp, trace.cpp, parse.cpp):
//  * Layers are linked top first: the texture written last is walked first.
//    A patterned texture can neither be layered over nor lie over others.
//  * A patterned texture's value goes through Search_Blend_Map (block
//    patterns index their entries) and the two entries' results blend
//    linearly; entries see the point after the pattern's transform and
//    turbulence.
//  * Shadow rays multiply the filter colours rgb * filter + transmit of all
//    layers; a stack with one opaque layer is opaque.
#include "core/materials/texture.h"

#include <algorithm>

#include "core/base/error.h"

namespace lucent {

TextureLayer::TextureLayer(const PigmentDesc& p, const FinishDesc& f, const NormalDesc* n)
    : pigment(p),
      finish(f),
      normal(n && n->pattern != PatternKind::Solid ? std::make_unique<Normal>(*n) : nullptr),
      specular_exponent(f.roughness > 0.0 ? 1.0 / f.roughness : 1e12),
      has_highlights(f.phong > 0.0 || f.specular > 0.0),
      lit(f.diffuse != 0.0 || f.diffuse_back != 0.0 || has_highlights) {}

TextureNode::TextureNode(const std::vector<TextureDesc>& layers) {
  if (layers.empty()) throw Error(SourceLoc{}, "texture without layers");
  const TextureDesc& top = layers.back();
  if (top.pattern == PatternKind::Solid) {
    bool any_opaque = false;
    for (auto it = layers.rbegin(); it != layers.rend(); ++it) {
      if (it->pattern != PatternKind::Solid)
        throw Error(it->loc, "a patterned texture cannot be layered");
      layers_.emplace_back(it->pigment, it->finish, it->normal.get());
      any_opaque = any_opaque || layers_.back().pigment.opaque();
    }
    opaque_ = any_opaque;
    return;
  }
  if (layers.size() > 1) throw Error(top.loc, "a patterned texture cannot be layered");
  pattern_ = std::make_unique<PatternEvaluator>(top.pattern, top.params);
  transform_ = top.transform;
  if (top.map.empty()) throw Error(top.loc, "patterned texture without textures");
  for (const TextureMapEntry& e : top.map) {
    values_.push_back(e.value);
    entries_.emplace_back(e.layers);
    opaque_ = opaque_ && entries_.back().opaque();
  }
  // Values need not increase: woods.inc has one map that steps back, and
  // POV-Ray's Search_Blend_Map (search_blend_map) takes the first entry at
  // or above the value, which stays well defined.
}

TextureNode::Pick TextureNode::pick(const Vec3& p) const {
  Vec3 local = pattern_->warp(transform_.is_identity() ? p : transform_.inverse_point(p));
  double v = pattern_->value(local);
  size_t prev = 0, cur = 0;
  if (pattern_->is_block()) {
    prev = cur = std::min(entries_.size() - 1, size_t(std::max(0.0, v)));
  } else {
    search_blend_map(values_, v, prev, cur);
  }
  double f = prev == cur ? 1.0 : (v - values_[prev]) / (values_[cur] - values_[prev]);
  return {&entries_[cur], &entries_[prev], f, local};
}

Color TextureNode::shadow_filter(const Vec3& p) const {
  if (pattern_) {
    Pick k = pick(p);
    Color c = k.cur->shadow_filter(k.local);
    if (k.prev == k.cur) return c;
    return k.f * c + (1.0 - k.f) * k.prev->shadow_filter(k.local);
  }
  Color c(1.0);
  for (const TextureLayer& l : layers_) {
    ColorFT cp = l.pigment.eval(p);
    c *= cp.rgb * cp.filter + Color(cp.transmit);
  }
  return c;
}

}  // namespace lucent
