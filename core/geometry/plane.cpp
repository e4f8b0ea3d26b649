// Plane intersection, inside test and normal. See plane.h for the conventions.
#include "core/geometry/plane.h"

#include <cmath>

#include "core/base/error.h"

namespace lucent {

namespace {

// POV-Ray's EPSILON, the slack of its plane inside test.
constexpr double kInsideTolerance = 1e-10;

}  // namespace

Plane::Plane(const Vec3& normal, double distance) {
  double len = glm::length(normal);
  if (!(len > 0.0) || !std::isfinite(len)) throw Error("plane normal must be non-zero");
  if (!std::isfinite(distance)) throw Error("plane distance must be finite");
  if (len == 1.0) {
    normal_ = normal;
    distance_ = distance;
  } else {
    normal_ = normal / len;
    distance_ = distance / len;
  }
}

void Plane::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  double denom = glm::dot(normal_, ray.direction);
  if (denom == 0.0) return;  // parallel: in the plane or never meets it
  double t = (distance_ - glm::dot(normal_, ray.origin)) / denom;
  if (std::isfinite(t) && t > tmin && t < tmax) out.push_back({t, 0, 0.0, 0.0});
}

bool Plane::inside(const Vec3& p) const {
  return glm::dot(normal_, p) - distance_ < kInsideTolerance;
}

Vec3 Plane::normal(const Vec3& /*p*/, const LocalCrossing& /*c*/) const {
  return normal_;
}

}  // namespace lucent
