// Rectangle and disk area lights (see area_light.h).
#include "core/lights/area_light.h"

#include <cmath>

#include "core/base/error.h"

namespace lucent {

Vec2 concentric_disk(const Vec2& u) {
  double a = 2.0 * u.x - 1.0, b = 2.0 * u.y - 1.0;
  if (a == 0.0 && b == 0.0) return Vec2(0.0);
  double r, phi;
  if (std::fabs(a) > std::fabs(b)) {
    r = a;
    phi = kPi / 4.0 * (b / a);
  } else {
    r = b;
    phi = kPi / 2.0 - kPi / 4.0 * (a / b);
  }
  return Vec2(r * std::cos(phi), r * std::sin(phi));
}

AreaLight::AreaLight(const PhysicalLightDesc& d) {
  const std::string what = "area light '" + d.name + "': ";
  disk_ = d.kind == PhysicalLightDesc::Kind::Disk;
  if (!is_finite(d.position) || !is_finite(d.direction) || !is_finite(d.axis_u) ||
      !is_finite(d.intensity) || !std::isfinite(d.size.x) || !std::isfinite(d.size.y))
    throw Error(d.loc, what + "position, direction, axis_u, size and radiance must be finite");
  if (min_component(d.intensity) < 0.0) throw Error(d.loc, what + "radiance must not be negative");
  if (!(d.size.x > 0.0) || !(d.size.y > 0.0))
    throw Error(d.loc, what + "both sizes must be positive (got " + std::to_string(d.size.x) +
                           " x " + std::to_string(d.size.y) + ")");
  double ln = glm::length(d.direction), lu = glm::length(d.axis_u);
  if (!(ln > 0.0)) throw Error(d.loc, what + "direction must not be zero");
  if (!(lu > 0.0)) throw Error(d.loc, what + "axis_u must not be zero");
  normal_ = d.direction / ln;
  u_ = d.axis_u / lu;
  // The ABI passes floats: allow their rounding, nothing more.
  if (std::fabs(glm::dot(normal_, u_)) > 1e-4)
    throw Error(d.loc, what + "axis_u must be perpendicular to direction (cosine " +
                           std::to_string(glm::dot(normal_, u_)) + ")");
  u_ = glm::normalize(u_ - normal_ * glm::dot(normal_, u_));
  v_ = glm::cross(normal_, u_);
  center_ = d.position;
  half_u_ = 0.5 * d.size.x;
  half_v_ = 0.5 * d.size.y;
  area_ = disk_ ? kPi * half_u_ * half_v_ : d.size.x * d.size.y;
  radiance_ = d.intensity;
}

bool AreaLight::sample(const Vec3& p, const Vec2& u, Vec3& wi, double& distance, Color& radiance,
                       double& pdf) const {
  // Behind the light or on its plane: it sends nothing there.
  if (!(glm::dot(p - center_, normal_) > 0.0)) return false;
  Vec2 s = disk_ ? concentric_disk(u) : Vec2(2.0 * u.x - 1.0, 2.0 * u.y - 1.0);
  Vec3 q = center_ + u_ * (s.x * half_u_) + v_ * (s.y * half_v_);
  Vec3 d = q - p;
  double d2 = glm::dot(d, d);
  if (!(d2 > 0.0)) return false;
  distance = std::sqrt(d2);
  wi = d / distance;
  double cos_l = -glm::dot(normal_, wi);
  if (!(cos_l > 1e-12)) return false;
  radiance = radiance_;
  pdf = d2 / (cos_l * area_);
  return true;
}

bool AreaLight::hit(const Ray& ray, double tmax, double& t, Color& radiance, double& pdf) const {
  double denom = glm::dot(ray.direction, normal_);
  if (!(denom < -1e-12)) return false;  // parallel, or arriving at the back face
  t = glm::dot(center_ - ray.origin, normal_) / denom;
  if (!(t > 0.0) || !(t < tmax)) return false;
  Vec3 q = ray.at(t) - center_;
  double a = glm::dot(q, u_) / half_u_, b = glm::dot(q, v_) / half_v_;
  if (disk_ ? a * a + b * b > 1.0 : std::fabs(a) > 1.0 || std::fabs(b) > 1.0) return false;
  radiance = radiance_;
  pdf = t * t / (-denom * area_);
  return true;
}

}  // namespace lucent
