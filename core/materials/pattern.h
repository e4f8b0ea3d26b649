// Pattern: a scalar function of a point in pattern space, the base of every
// POV-Ray pattern. Block patterns (checker, and later hexagon, brick) return
// the index of the map entry to use; continuous patterns (gradient, bozo, …)
// return a value in [0, 1] that a colour or pigment map interpolates.
#pragma once

#include <memory>

#include "core/math/types.h"
#include "core/scene/material_desc.h"

namespace lucent {

class Pattern {
 public:
  virtual ~Pattern() = default;
  virtual double value(const Vec3& p) const = 0;
  // True when value() is a block index rather than a position in a map.
  virtual bool is_block() const { return false; }
};

// POV-Ray's checker: unit cubes alternating between entries 0 and 1. A tiny
// bias (POV-Ray's EPSILON, 1e-10) keeps points on integer planes stable.
class CheckerPattern final : public Pattern {
 public:
  double value(const Vec3& p) const override;
  bool is_block() const override { return true; }
};

// The pattern object for a PatternKind; nullptr for Solid.
std::unique_ptr<Pattern> make_pattern(PatternKind kind);

}  // namespace lucent
