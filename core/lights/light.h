// Light: a render-ready POV-Ray light source (point, spot, parallel, each
// optionally an area light) and the queries shading needs: the direction,
// distance and attenuated colour of the light as seen from a point (POV-Ray
// 3.7's ComputeOneWhiteLightRay and Attenuate_Light), and the positions of an
// area light's grid points.
#pragma once

#include "core/math/types.h"
#include "core/desc/scene_desc.h"

namespace lucent {

struct LightSample {
  Vec3 direction;   // unit, from the point toward the light
  double distance;  // along `direction` to the light (the shadow ray's length)
  Color color;      // light colour after spot and distance attenuation
};

class Light {
 public:
  explicit Light(const LightDesc& d);  // throws Error on a degenerate spot/parallel axis

  // Toward the light's centre, with the colour attenuated there.
  LightSample sample(const Vec3& p) const;
  // Only the ray toward the centre moved by `offset` (an area light's grid
  // point); `color` is left unattenuated.
  LightSample ray_to(const Vec3& p, const Vec3& offset) const;
  // Spot and distance attenuation for a ray from the lit point.
  double attenuation(const Vec3& direction, double distance) const;

  bool shadowless() const { return shadowless_; }
  const Vec3& position() const { return position_; }
  const Color& color() const { return color_; }

  // ---- area lights ----
  bool area() const { return area_; }
  int size1() const { return size1_; }
  int size2() const { return size2_; }
  int adaptive() const { return adaptive_; }
  bool jitter() const { return jitter_; }
  bool area_illumination() const { return area_ && area_illumination_; }
  // The grid axes seen from p (turned to face p with `orient`).
  void area_axes(const Vec3& p, Vec3& axis1, Vec3& axis2) const;
  // The offset from the centre of grid position (u, v), where u and v may
  // carry jitter (POV-Ray's square and circular layouts).
  Vec3 grid_offset(double u, double v, const Vec3& axis1, const Vec3& axis2) const;

 private:
  LightDesc::Kind kind_;
  Vec3 position_;
  Color color_;
  Vec3 point_at_;
  Vec3 axis_{0.0, 0.0, 1.0};  // unit, from the light toward point_at
  double cos_radius_ = 0.0;
  double cos_falloff_ = 0.0;
  double tightness_ = 0.0;
  double fade_distance_ = 0.0;
  double fade_power_ = 0.0;
  bool shadowless_ = false;
  bool area_ = false;
  Vec3 axis1_{0.0}, axis2_{0.0};
  int size1_ = 1, size2_ = 1;
  int adaptive_ = 100;
  bool jitter_ = false, circular_ = false, orient_ = false, area_illumination_ = false;
};

}  // namespace lucent
