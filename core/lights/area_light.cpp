// Rectangle and disk area lights (see area_light.h).
#include "core/lights/area_light.h"

#include <algorithm>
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

namespace {

constexpr double kMinSolidAngle = 1e-3;  // below it, area sampling

double angle_between_normals(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(-glm::dot(a, b), -1.0, 1.0));
}

}  // namespace

AreaLight::SphericalRect AreaLight::spherical_rect(const Vec3& p) const {
  SphericalRect r{};
  if (disk_) return r;
  // The rectangle's corner and edges in a frame at p whose z points away
  // from the rectangle's plane (z0 < 0).
  Vec3 corner = center_ - u_ * half_u_ - v_ * half_v_;
  r.o = p;
  r.x = u_;
  r.y = v_;
  r.z = normal_;  // u x v = normal; p is on the normal side
  Vec3 d = corner - p;
  r.z0 = glm::dot(d, r.z);
  if (r.z0 > 0.0) {
    r.z = -r.z;
    r.z0 = -r.z0;
  }
  if (!(r.z0 < 0.0)) return r;
  r.x0 = glm::dot(d, r.x);
  r.y0 = glm::dot(d, r.y);
  r.x1 = r.x0 + 2.0 * half_u_;
  r.y1 = r.y0 + 2.0 * half_v_;
  // Normals of the four planes through p and an edge.
  Vec3 n0 = glm::normalize(Vec3(0.0, r.z0, -r.y0));
  Vec3 n1 = glm::normalize(Vec3(-r.z0, 0.0, r.x1));
  Vec3 n2 = glm::normalize(Vec3(0.0, -r.z0, r.y1));
  Vec3 n3 = glm::normalize(Vec3(r.z0, 0.0, -r.x0));
  double g0 = angle_between_normals(n0, n1), g1 = angle_between_normals(n1, n2);
  double g2 = angle_between_normals(n2, n3), g3 = angle_between_normals(n3, n0);
  r.b0 = n0.z;
  r.b1 = n2.z;
  r.k = 2.0 * kPi - g2 - g3;
  double s = g0 + g1 - r.k;
  r.solid_angle = std::isfinite(s) && s >= kMinSolidAngle ? s : 0.0;
  return r;
}

double AreaLight::pdf_to(const Vec3& p, const Vec3& q, const Vec3& wi) const {
  SphericalRect r = spherical_rect(p);
  if (r.solid_angle > 0.0) return 1.0 / r.solid_angle;
  double cos_l = -glm::dot(normal_, wi);
  if (!(cos_l > 1e-12)) return 0.0;
  Vec3 d = q - p;
  return glm::dot(d, d) / (cos_l * area_);
}

bool AreaLight::sample(const Vec3& p, const Vec2& u, Vec3& wi, double& distance, Color& radiance,
                       double& pdf) const {
  // Behind the light or on its plane: it sends nothing there.
  if (!(glm::dot(p - center_, normal_) > 0.0)) return false;
  Vec3 q;
  SphericalRect r = spherical_rect(p);
  if (r.solid_angle > 0.0) {
    // Urena et al.'s inversion: first the x coordinate by the solid angle
    // to its left, then y uniformly in the height it subtends.
    double au = u.x * r.solid_angle + r.k;
    double fu = (std::cos(au) * r.b0 - r.b1) / std::sin(au);
    double cu = std::clamp((fu > 0.0 ? 1.0 : -1.0) / std::sqrt(fu * fu + r.b0 * r.b0), -1.0, 1.0);
    double xu = std::clamp(-(cu * r.z0) / std::sqrt(std::max(1e-300, 1.0 - cu * cu)), r.x0, r.x1);
    double dd = std::sqrt(xu * xu + r.z0 * r.z0);
    double h0 = r.y0 / std::sqrt(dd * dd + r.y0 * r.y0), h1 = r.y1 / std::sqrt(dd * dd + r.y1 * r.y1);
    double hv = h0 + u.y * (h1 - h0), hv2 = hv * hv;
    double yv = hv2 < 1.0 - 1e-12 ? std::clamp(hv * dd / std::sqrt(1.0 - hv2), r.y0, r.y1) : r.y1;
    q = p + r.x * xu + r.y * yv + r.z * r.z0;
    pdf = 1.0 / r.solid_angle;
  } else {
    Vec2 s = disk_ ? concentric_disk(u) : Vec2(2.0 * u.x - 1.0, 2.0 * u.y - 1.0);
    q = center_ + u_ * (s.x * half_u_) + v_ * (s.y * half_v_);
  }
  Vec3 d = q - p;
  double d2 = glm::dot(d, d);
  if (!(d2 > 0.0)) return false;
  distance = std::sqrt(d2);
  wi = d / distance;
  double cos_l = -glm::dot(normal_, wi);
  if (!(cos_l > 1e-12)) return false;
  radiance = radiance_;
  if (!(r.solid_angle > 0.0)) pdf = d2 / (cos_l * area_);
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
  pdf = pdf_to(ray.origin, ray.at(t), ray.direction);
  return pdf > 0.0;
}

}  // namespace lucent
