// Pigment: the render-ready form of PigmentDesc. Evaluates the colour (with
// filter and transmit) at a world-space point as POV-Ray's Compute_Pigment
// does: the point goes into pattern space through the pigment's transform,
// classic turbulence displaces it, the pattern (with frequency, phase and
// wave) gives a value, and the map picks or blends entries; entries are
// pigments themselves (POV-Ray's pigment_map), evaluated at the displaced
// point.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/materials/pattern.h"
#include "core/desc/material_desc.h"

namespace lucent {

// POV-Ray's default colour map for a pattern pigment without one.
std::vector<PigmentMapEntry> default_pigment_map(PatternKind kind);

class Pigment {
 public:
  explicit Pigment(const PigmentDesc& desc);  // throws Error on a malformed map
  Pigment(Pigment&&) noexcept = default;
  Pigment& operator=(Pigment&&) noexcept = default;

  ColorFT eval(const Vec3& world_point) const {
    return eval_local(identity_ ? world_point : transform_.inverse_point(world_point));
  }
  // The value the map lookup sees at a world point (after transform,
  // turbulence, frequency, phase and wave); nullopt for a solid pigment.
  std::optional<double> pattern_value(const Vec3& world_point) const;
  // True when every colour the pigment can give has zero filter and transmit.
  bool opaque() const { return opaque_; }

 private:
  ColorFT eval_local(const Vec3& p) const;

  bool solid_ = true;
  bool identity_ = true;
  ColorFT color_{};
  std::unique_ptr<PatternEvaluator> pattern_;
  std::vector<double> values_;
  std::vector<Pigment> entries_;
  Transform transform_;
  bool opaque_ = true;
};

}  // namespace lucent
