// Light sampling after POV-Ray 3.7 (backend/lighting/point.cpp facts):
// - spot: c = cos(angle between the spot axis and the ray from the light);
//   c <= 0 gives no light; otherwise c^tightness, times a smooth cubic from 0 at
//   cos(falloff) to 1 at cos(radius) when c < cos(radius);
// - fade: 2 / (1 + (d / fade_distance)^fade_power) when both are set;
// - parallel: light arrives along the fixed axis; the shadow ray's length is
//   the distance to the light's plane through `position`.
#include "core/lights/light.h"

#include <cmath>

#include "core/base/error.h"

namespace lucent {

namespace {

double smooth_cubic(double low, double high, double x) {
  if (x < low) return 0.0;
  if (x >= high) return 1.0;
  double t = (x - low) / (high - low);
  return (3.0 - 2.0 * t) * t * t;
}

}  // namespace

Light::Light(const LightDesc& d)
    : kind_(d.kind),
      position_(d.position),
      color_(d.color),
      cos_radius_(std::cos(radians(d.radius))),
      cos_falloff_(std::cos(radians(d.falloff))),
      tightness_(d.tightness),
      fade_distance_(d.fade_distance),
      fade_power_(d.fade_power),
      shadowless_(d.shadowless) {
  if (kind_ != LightDesc::Kind::Point) {
    Vec3 axis = d.point_at - d.position;
    double len = glm::length(axis);
    if (!(len > 1e-10)) throw Error(d.loc, "light_source: point_at coincides with the light position");
    axis_ = axis / len;
  }
}

LightSample Light::sample(const Vec3& p) const {
  LightSample s;
  Vec3 to_light = position_ - p;
  s.distance = glm::length(to_light);
  s.direction = s.distance > 0.0 ? to_light / s.distance : Vec3(0.0, 1.0, 0.0);
  if (kind_ == LightDesc::Kind::Parallel) {
    s.distance *= -glm::dot(axis_, s.direction);
    s.direction = -axis_;
  }
  double attenuation = 1.0;
  if (kind_ == LightDesc::Kind::Spot) {
    double c = -glm::dot(s.direction, axis_);
    if (c <= 0.0) {
      s.color = Color(0.0);
      return s;
    }
    attenuation = tightness_ != 0.0 ? std::pow(c, tightness_) : 1.0;
    if (cos_radius_ > 0.0 && c < cos_radius_) attenuation *= smooth_cubic(cos_falloff_, cos_radius_, c);
  }
  if (attenuation > 0.0 && fade_power_ > 0.0 && std::fabs(fade_distance_) > 1e-10)
    attenuation *= 2.0 / (1.0 + std::pow(s.distance / fade_distance_, fade_power_));
  s.color = color_ * attenuation;
  return s;
}

}  // namespace lucent
