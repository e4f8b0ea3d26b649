// Texture: the render-ready form of a POV-Ray texture. A node is either a
// stack of plain layers (pigment, finish, optional normal; top layer first,
// as POV-Ray walks them) or one patterned texture (texture_map or a block
// pattern of textures) whose pattern picks and blends entry nodes, evaluated
// at the point in the pattern's space. The integrator walks the tree; this
// file only evaluates its parts.
#pragma once

#include <memory>
#include <vector>

#include "core/materials/normal.h"
#include "core/materials/pigment.h"
#include "core/desc/material_desc.h"

namespace lucent {

struct TextureLayer {
  TextureLayer(const PigmentDesc& pigment, const FinishDesc& finish, const NormalDesc* normal);

  Pigment pigment;
  FinishDesc finish;
  std::unique_ptr<Normal> normal;  // null: the surface normal as is
  double specular_exponent;        // POV-Ray stores 1/roughness
  bool has_highlights;
  bool lit;  // needs light sources at all
};

class TextureNode {
 public:
  // `layers` bottom first, as written (a patterned texture stands alone).
  explicit TextureNode(const std::vector<TextureDesc>& layers);  // throws Error when malformed
  TextureNode(TextureNode&&) noexcept = default;
  TextureNode& operator=(TextureNode&&) noexcept = default;

  bool patterned() const { return pattern_ != nullptr; }
  // Plain: the layers, top first.
  const std::vector<TextureLayer>& layers() const { return layers_; }

  // Patterned: which entries apply at point p (in the enclosing space). The
  // colour is f * entry(cur) + (1 - f) * entry(prev); `local` is the point
  // the entries see (pattern space, after turbulence).
  struct Pick {
    const TextureNode* cur;
    const TextureNode* prev;  // == cur when one entry alone applies
    double f;
    Vec3 local;
  };
  Pick pick(const Vec3& p) const;
  const Transform& transform() const { return transform_; }

  // The colour that light passing the surface at p is filtered by
  // (POV-Ray's ComputeShadowTexture without distance attenuation).
  Color shadow_filter(const Vec3& p) const;
  // True when no point can let light through.
  bool opaque() const { return opaque_; }

 private:
  std::vector<TextureLayer> layers_;
  std::unique_ptr<PatternEvaluator> pattern_;
  Transform transform_;
  std::vector<double> values_;
  std::vector<TextureNode> entries_;
  bool opaque_ = true;
};

}  // namespace lucent
