// Sphere intersection, inside test, normal and uv; and the stable quadratic
// solver shared by the quadric shapes. See sphere.h for the conventions.
#include "core/geometry/sphere.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/base/error.h"

namespace lucent {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

}  // namespace

double accurate_discriminant(double a, double h, double c) {
  double ac = a * c;
  double ac_error = std::fma(a, c, -ac);  // exact: a c = ac + ac_error
  return std::fma(h, h, -ac) - ac_error;
}

Sphere::Sphere(const Vec3& center, double radius) : center_(center), radius_(radius) {
  if (!(radius >= 0.0) || !std::isfinite(radius)) throw Error("sphere radius must be >= 0");
  if (!is_finite(center)) throw Error("sphere center must be finite");
}

void Sphere::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  if (radius_ == 0.0) return;
  const Vec3& d = ray.direction;
  Vec3 oc = ray.origin - center_;
  double a = glm::dot(d, d);
  if (a == 0.0) return;
  double h = glm::dot(oc, d);
  double c = glm::dot(oc, oc) - radius_ * radius_;
  // The discriminant from the closest approach: h^2 - a c = a (r^2 - |perp|^2),
  // where perp is the offset of the ray's closest point from the centre. This
  // stays accurate for a far-away small sphere, where h^2 - a c cancels badly.
  Vec3 perp = oc - (h / a) * d;
  double disc_over_a = radius_ * radius_ - glm::dot(perp, perp);
  // Rounding in perp is a few ulps of |oc|, so |perp|^2 carries an error of a
  // few ulps of r |oc|; anything below that is a tangent ray. (The textbook
  // h^2 - a c would need a bound of a few ulps of h^2; this form is more
  // accurate, so its bound is tighter and merges fewer distinct roots.)
  double tol_over_a = 16.0 * kEps * radius_ * (radius_ + glm::length(oc));
  double roots[2];
  int n = stable_quadratic_roots(a, h, c, a * disc_over_a, a * tol_over_a, roots);
  for (int i = 0; i < n; ++i) {
    if (roots[i] > tmin && roots[i] < tmax) out.push_back({roots[i], 0, 0.0, 0.0});
  }
}

bool Sphere::inside(const Vec3& p) const {
  Vec3 v = p - center_;
  return glm::dot(v, v) < radius_ * radius_;
}

Vec3 Sphere::normal(const Vec3& p, const LocalCrossing& /*c*/) const {
  Vec3 v = p - center_;
  double len = glm::length(v);
  if (len == 0.0) return {0.0, 1.0, 0.0};  // only at the centre, never on the surface
  return v / len;
}

Bounds Sphere::bounds() const {
  Vec3 r(radius_);
  return {center_ - r, center_ + r};
}

Vec2 Sphere::uv(const Vec3& p, const LocalCrossing& /*c*/) const {
  Vec3 v = p - center_;
  double len = glm::length(v);
  if (len == 0.0) return {0.0, 0.0};
  v /= len;
  double lat = 0.5 + std::asin(std::clamp(v.y, -1.0, 1.0)) / kPi;
  double u = 0.0;
  if (v.x * v.x + v.z * v.z > 1e-20) {  // away from the poles, where any u will do
    u = std::atan2(v.z, v.x) / (2.0 * kPi);
    if (u < 0.0) u += 1.0;
    if (u >= 1.0) u = 0.0;
  }
  return {u, lat};
}

}  // namespace lucent
