// PhysicalLight: a render-ready point, spot or directional light in Cycles'
// radiometric units (pbr_desc.h), as the path tracer samples it. A point or
// spot light with a radius is a sphere of uniform radiance I / (pi r^2)
// sampled by the cone it subtends; a directional light with an angle is a
// cone of directions of radiance E / (pi sin^2(angle / 2)). Both give the
// same light as the sharp light far away, with soft shadows near. Spots use
// glTF's smooth cone falloff between the inner and outer angles, or Cycles'
// (cos to the axis times a smoothstep) when the description asks. Rectangle
// and disk lights are AreaLight's (area_light.h), the only kind camera rays
// see (Cycles 3.4 shows area lights to the camera).
#pragma once

#include "core/lights/area_light.h"
#include "core/math/types.h"
#include "core/desc/pbr_desc.h"

namespace lucent {

struct LightRay {
  Vec3 wi{0.0};          // unit, toward the light
  double distance = 0.0;  // to the light (kInfinity for directional)
  Color radiance{0.0};    // arriving radiance (delta lights: the irradiance factor I/d^2)
  double pdf = 0.0;       // solid angle pdf; 1 for delta lights
  bool delta = false;
};

class PhysicalLight {
 public:
  explicit PhysicalLight(const PhysicalLightDesc& d);  // throws Error on bad values

  LightRay sample(const Vec3& p, const Vec2& u) const;
  // For paths that find the light by chance: a sphere light (radius > 0)
  // hit by the ray before `tmax`, or a directional light with an angle seen
  // by an escaping ray (`tmax` infinite); the radiance and, for MIS, the pdf
  // sample() would have had for that direction from the ray's origin.
  bool hit(const Ray& ray, double tmax, double& t, Color& radiance, double& pdf) const;
  bool can_be_hit() const;
  // Whether camera rays see the light itself (rectangle and disk lights,
  // unless their description hides them).
  bool visible_to_camera() const { return is_area_ && d_.visible_to_camera; }
  // A rough power for choosing between lights (W).
  double power(double scene_radius) const;
  PhysicalLightDesc::Kind kind() const { return d_.kind; }

 private:
  double spot_factor(const Vec3& wi) const;

  PhysicalLightDesc d_;
  bool is_area_ = false;
  AreaLight area_;  // rectangle and disk
  double cos_outer_ = 0.0, angle_scale_ = 1.0, angle_offset_ = 0.0;
  double cos_half_angle_ = 1.0;  // directional: cos of half the angular diameter
};

// A direction uniformly inside the cone of half-angle acos(cos_max) around
// `axis` (unit); the pdf is 1 / (2 pi (1 - cos_max)).
Vec3 sample_cone(const Vec3& axis, double cos_max, const Vec2& u);

}  // namespace lucent
