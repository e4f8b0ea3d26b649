// Normal: the render-ready form of NormalDesc, POV-Ray's Perturb_Normal. It
// takes a unit surface normal into the pattern's space (by the transpose of
// the pattern's linear map, renormalised unless no_bump_scale), perturbs it
// there, and brings it back (inverse transpose, renormalised). A NormalDesc
// of pattern Solid (no pattern, or one Lucent lacks) leaves normals as is.
#pragma once

#include <memory>
#include <vector>

#include "core/materials/pattern.h"
#include "core/desc/material_desc.h"

namespace lucent {

class Normal {
 public:
  explicit Normal(const NormalDesc& desc);  // throws Error on a malformed map
  Normal(Normal&&) noexcept = default;
  Normal& operator=(Normal&&) noexcept = default;

  // The perturbed normal for the unit normal n at point p (both in the space
  // the normal's transform maps from: world space, or the pattern space of an
  // enclosing texture pattern), of unit length.
  Vec3 perturb(const Vec3& p, const Vec3& n) const;

  // A normal direction between world space and the pattern space of
  // `transform` (POV-Ray's Warp_Normal / UnWarp_Normal).
  static Vec3 to_pattern(const Transform& transform, const Vec3& n, bool normalise);
  static Vec3 from_pattern(const Transform& transform, const Vec3& n, bool normalise);

 private:
  // Perturb_Normal itself: unit length only when the normal is normalised.
  Vec3 perturb_raw(const Vec3& p, const Vec3& n) const;
  Vec3 perturb_slope(const Vec3& tp, Vec3 n) const;
  double slope_value(double v) const;

  PatternKind kind_;
  PatternParams params_;
  double amount_;
  double accuracy_;
  bool normalise_;  // !no_bump_scale
  Transform transform_;
  std::unique_ptr<PatternEvaluator> pattern_;
  std::unique_ptr<WaveSources> waves_;
  std::vector<double> values_;   // normal_map (or slope_map) entry values
  std::vector<Normal> entries_;  // normal_map
  std::vector<SlopeMapEntry> slopes_;
};

}  // namespace lucent
