// Pigment: the render-ready form of PigmentDesc. Evaluates the colour (with
// filter and transmit) at a world-space point: the point goes into pattern
// space through the pigment's transform, the pattern picks or blends map
// entries, and entries are pigments themselves (POV-Ray's pigment_map).
#pragma once

#include <memory>
#include <vector>

#include "core/materials/pattern.h"
#include "core/scene/material_desc.h"

namespace lucent {

class Pigment {
 public:
  explicit Pigment(const PigmentDesc& desc);  // throws Error on a malformed map
  Pigment(Pigment&&) noexcept = default;
  Pigment& operator=(Pigment&&) noexcept = default;

  ColorFT eval(const Vec3& world_point) const {
    return eval_local(identity_ ? world_point : transform_.inverse_point(world_point));
  }
  // True when every colour the pigment can give has zero filter and transmit.
  bool opaque() const { return opaque_; }

 private:
  ColorFT eval_local(const Vec3& p) const;

  bool solid_ = true;
  bool identity_ = true;
  ColorFT color_{};
  std::unique_ptr<Pattern> pattern_;
  std::vector<double> values_;
  std::vector<Pigment> entries_;
  Transform transform_;
  bool opaque_ = true;
};

}  // namespace lucent
