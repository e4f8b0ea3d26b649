// Light: a render-ready POV-Ray light source (point, spot, parallel) and the
// one query shading needs: the direction, distance and attenuated colour of
// the light as seen from a point, after POV-Ray 3.7's Attenuate_Light.
#pragma once

#include "core/math/types.h"
#include "core/scene/scene_desc.h"

namespace lucent {

struct LightSample {
  Vec3 direction;   // unit, from the point toward the light
  double distance;  // along `direction` to the light (the shadow ray's length)
  Color color;      // light colour after spot and distance attenuation
};

class Light {
 public:
  explicit Light(const LightDesc& d);  // throws Error on a degenerate spot/parallel axis

  LightSample sample(const Vec3& p) const;
  bool shadowless() const { return shadowless_; }
  const Vec3& position() const { return position_; }

 private:
  LightDesc::Kind kind_;
  Vec3 position_;
  Color color_;
  Vec3 axis_{0.0, 0.0, 1.0};  // unit, from the light toward point_at
  double cos_radius_ = 0.0;
  double cos_falloff_ = 0.0;
  double tightness_ = 0.0;
  double fade_distance_ = 0.0;
  double fade_power_ = 0.0;
  bool shadowless_ = false;
};

}  // namespace lucent
