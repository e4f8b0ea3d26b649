// Physical lights (see physical_light.h).
#include "core/lights/physical_light.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/bsdf/bsdf.h"

namespace lucent {

Vec3 sample_cone(const Vec3& axis, double cos_max, const Vec2& u) {
  double cos_t = 1.0 - u.x * (1.0 - cos_max);
  double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  double phi = 2.0 * kPi * u.y;
  Frame f = Frame::from_normal(axis);
  return glm::normalize(f.to_world(Vec3(sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t)));
}

PhysicalLight::PhysicalLight(const PhysicalLightDesc& d) : d_(d) {
  if (d.kind == PhysicalLightDesc::Kind::Rectangle || d.kind == PhysicalLightDesc::Kind::Disk) {
    area_ = AreaLight(d);  // validates
    is_area_ = true;
    return;
  }
  if (!is_finite(d.position) || !is_finite(d.intensity) || !is_finite(d.direction) ||
      !std::isfinite(d.radius) || !std::isfinite(d.angle))
    throw Error(d.loc, "light '" + d.name + "': position, direction and intensity must be finite");
  if (min_component(d.intensity) < 0.0 || d.radius < 0.0 || d.angle < 0.0)
    throw Error(d.loc, "light '" + d.name + "': intensity, radius and angle must not be negative");
  if (d.kind != PhysicalLightDesc::Kind::Point) {
    double len = glm::length(d.direction);
    if (!(len > 0.0)) throw Error(d.loc, "light '" + d.name + "': direction must not be zero");
    d_.direction = d.direction / len;
  }
  if (d.kind == PhysicalLightDesc::Kind::Spot) {
    double outer = std::clamp(d.outer_cone, 0.0, kPi / 2.0);
    double inner = std::clamp(d.inner_cone, 0.0, outer);
    cos_outer_ = std::cos(outer);
    angle_scale_ = 1.0 / std::max(1e-3, std::cos(inner) - cos_outer_);
    angle_offset_ = -cos_outer_ * angle_scale_;
  }
  if (d.kind == PhysicalLightDesc::Kind::Directional)
    cos_half_angle_ = std::cos(std::min(d.angle, kPi) * 0.5);
}

double PhysicalLight::spot_factor(const Vec3& wi) const {
  if (d_.kind != PhysicalLightDesc::Kind::Spot) return 1.0;
  double cd = glm::dot(d_.direction, -wi);
  double a = std::clamp(cd * angle_scale_ + angle_offset_, 0.0, 1.0);
  return a * a;
}

LightRay PhysicalLight::sample(const Vec3& p, const Vec2& u) const {
  LightRay r;
  if (is_area_) {
    if (!area_.sample(p, u, r.wi, r.distance, r.radiance, r.pdf)) r = LightRay{};
    return r;
  }
  if (d_.kind == PhysicalLightDesc::Kind::Directional) {
    r.distance = kInfinity;
    if (cos_half_angle_ >= 1.0 - 1e-12) {
      r.wi = -d_.direction;
      r.radiance = d_.intensity;
      r.pdf = 1.0;
      r.delta = true;
      return r;
    }
    r.wi = sample_cone(-d_.direction, cos_half_angle_, u);
    double sin2 = 1.0 - cos_half_angle_ * cos_half_angle_;
    r.radiance = d_.intensity / (kPi * sin2);
    r.pdf = 1.0 / (2.0 * kPi * (1.0 - cos_half_angle_));
    return r;
  }
  Vec3 to = d_.position - p;
  double d2 = glm::dot(to, to);
  double dist = std::sqrt(d2);
  if (!(dist > 0.0)) return r;  // at the light: nothing
  Vec3 axis = to / dist;
  double rad = d_.radius;
  if (rad <= 0.0 || dist <= rad * 1.0001) {  // a point (or inside the sphere)
    r.wi = axis;
    r.distance = dist;
    r.radiance = d_.intensity * (spot_factor(axis) / d2);
    r.pdf = 1.0;
    r.delta = true;
    return r;
  }
  double sin2_max = rad * rad / d2;
  double cos_max = std::sqrt(std::max(0.0, 1.0 - sin2_max));
  r.wi = sample_cone(axis, cos_max, u);
  // Distance to the sphere along wi.
  double b = glm::dot(r.wi, to);
  double disc = std::max(0.0, b * b - (d2 - rad * rad));
  r.distance = b - std::sqrt(disc);
  r.radiance = d_.intensity * (spot_factor(axis) / (kPi * rad * rad));
  r.pdf = 1.0 / (2.0 * kPi * (1.0 - cos_max));
  return r;
}

bool PhysicalLight::can_be_hit() const {
  if (is_area_) return true;
  if (d_.kind == PhysicalLightDesc::Kind::Directional) return cos_half_angle_ < 1.0 - 1e-12;
  return d_.radius > 0.0;
}

bool PhysicalLight::hit(const Ray& ray, double tmax, double& t, Color& radiance, double& pdf) const {
  if (!can_be_hit()) return false;
  if (is_area_) return area_.hit(ray, tmax, t, radiance, pdf);
  if (d_.kind == PhysicalLightDesc::Kind::Directional) {
    if (tmax < kInfinity || glm::dot(ray.direction, -d_.direction) < cos_half_angle_) return false;
    t = kInfinity;
    radiance = d_.intensity / (kPi * (1.0 - cos_half_angle_ * cos_half_angle_));
    pdf = 1.0 / (2.0 * kPi * (1.0 - cos_half_angle_));
    return true;
  }
  Vec3 to = d_.position - ray.origin;
  double d2 = glm::dot(to, to), r2 = d_.radius * d_.radius;
  if (d2 <= r2 * 1.0002) return false;  // inside: sampled as a point
  double b = glm::dot(ray.direction, to);
  double disc = b * b - (d2 - r2);
  if (disc < 0.0 || b <= 0.0) return false;
  t = b - std::sqrt(disc);
  if (!(t > 0.0) || t >= tmax) return false;
  double dist = std::sqrt(d2);
  double cos_max = std::sqrt(std::max(0.0, 1.0 - r2 / d2));
  radiance = d_.intensity * (spot_factor(to / dist) / (kPi * r2));
  pdf = 1.0 / (2.0 * kPi * (1.0 - cos_max));
  return true;
}

double PhysicalLight::power(double scene_radius) const {
  double l = luminance(d_.intensity);
  if (is_area_) return l * kPi * area_.area();
  if (d_.kind == PhysicalLightDesc::Kind::Directional) return l * kPi * scene_radius * scene_radius;
  return l * 4.0 * kPi;  // spots too: the cone shapes it, it does not concentrate it
}

}  // namespace lucent
