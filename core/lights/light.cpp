// Light sampling after POV-Ray 3.7 (backend/lighting/point.cpp and
// trace.cpp's light-ray facts):
// - spot: c = cos(angle between the spot axis and the ray from the light);
//   c <= 0 gives no light; otherwise c^tightness, times a smooth cubic from 0 at
//   cos(falloff) to 1 at cos(radius) when c < cos(radius);
// - fade: 2 / (1 + (d / fade_distance)^fade_power) when both are set;
// - parallel: light arrives along the fixed axis; the shadow ray's length is
//   the distance to the light's plane through `position`. A parallel area
//   light's grid point c sends its light along c - point_at instead.
// - area grid point (u, v) of an n1 x n2 light sits at
//   axis1 * (u/(n1-1) - 0.5) + axis2 * (v/(n2-1) - 0.5); `circular` maps the
//   square onto a disc (both coordinates offset by 0.001 and scaled by
//   max(|u|,|v|) / |(u,v)|); `orient` turns the axes square to the ray.
#include "core/lights/light.h"

#include <cmath>

#include "core/math/fast_pow.h"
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
      point_at_(d.point_at),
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
  if (d.area) {
    if (d.size1 < 1 || d.size2 < 1) throw Error(d.loc, "area_light sizes must be at least 1");
    if (d.circular && (d.size1 < 2 || d.size2 < 2))
      throw Error(d.loc, "a circular area_light needs more than 1 point per axis");
    area_ = true;
    axis1_ = d.axis1;
    axis2_ = d.axis2;
    size1_ = d.size1;
    size2_ = d.size2;
    adaptive_ = d.adaptive;
    jitter_ = d.jitter;
    circular_ = d.circular;
    orient_ = d.orient;
    area_illumination_ = d.area_illumination;
  }
}

LightSample Light::ray_to(const Vec3& p, const Vec3& offset) const {
  LightSample s;
  Vec3 center = position_ + offset;
  Vec3 to_light = center - p;
  s.distance = glm::length(to_light);
  s.direction = s.distance > 0.0 ? to_light / s.distance : Vec3(0.0, 1.0, 0.0);
  if (kind_ == LightDesc::Kind::Parallel) {
    if (area_) {
      Vec3 v = center - point_at_;
      double len = glm::length(v);
      v = len > 0.0 ? v / len : -axis_;
      s.distance *= glm::dot(v, s.direction);
      s.direction = v;
    } else {
      s.distance *= -glm::dot(axis_, s.direction);
      s.direction = -axis_;
    }
  }
  s.color = color_;
  return s;
}

double Light::attenuation(const Vec3& direction, double distance) const {
  double attenuation = 1.0;
  if (kind_ == LightDesc::Kind::Spot) {
    double c = -glm::dot(direction, axis_);
    if (c <= 0.0) return 0.0;
    attenuation = tightness_ != 0.0 ? pow_fast(c, tightness_) : 1.0;
    if (cos_radius_ > 0.0 && c < cos_radius_) attenuation *= smooth_cubic(cos_falloff_, cos_radius_, c);
  }
  if (attenuation > 0.0 && fade_power_ > 0.0 && std::fabs(fade_distance_) > 1e-10)
    attenuation *= 2.0 / (1.0 + pow_fast(distance / fade_distance_, fade_power_));
  return attenuation;
}

LightSample Light::sample(const Vec3& p) const {
  LightSample s = ray_to(p, Vec3(0.0));
  s.color = color_ * attenuation(s.direction, s.distance);
  return s;
}

void Light::area_axes(const Vec3& p, Vec3& axis1, Vec3& axis2) const {
  axis1 = axis1_;
  axis2 = axis2_;
  if (!orient_) return;
  Vec3 d = ray_to(p, Vec3(0.0)).direction;
  double len = glm::length(axis1_);
  // Too close to vertical for the z axis: use the y axis as the horizon.
  Vec3 temp = std::fabs(std::fabs(d.z) - 1.0) < 0.01 ? Vec3(0.0, 1.0, 0.0) : Vec3(0.0, 0.0, 1.0);
  axis1 = glm::normalize(glm::cross(d, temp));
  axis2 = glm::normalize(glm::cross(d, axis1));
  axis1 *= len;
  axis2 *= len;
}

Vec3 Light::grid_offset(double u, double v, const Vec3& axis1, const Vec3& axis2) const {
  if (circular_) {
    u = u / double(size1_ - 1) - 0.5 + 0.001;
    v = v / double(size2_ - 1) - 0.5 + 0.001;
    double scale = std::max(std::fabs(u), std::fabs(v)) / std::sqrt(u * u + v * v);
    return axis1 * (u * scale) + axis2 * (v * scale);
  }
  Vec3 o(0.0);
  if (size1_ > 1) o += axis1 * (u / double(size1_ - 1) - 0.5);
  if (size2_ > 1) o += axis2 * (v / double(size2_ - 1) - 0.5);
  return o;
}

}  // namespace lucent
