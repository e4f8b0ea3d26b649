// Disc intersection, inside test, normal and bounds. See disc.h for the
// conventions.
#include "core/geometry/disc.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"

namespace lucent {

Disc::Disc(const Vec3& center, const Vec3& normal, double radius, double hole_radius)
    : center_(center), radius_(radius), hole_radius_(hole_radius) {
  if (!is_finite(center)) throw Error("disc center must be finite");
  require_disc_normal(normal);
  double len = glm::length(normal);
  normal_ = normal / len;
  if (!(radius >= 0.0) || !std::isfinite(radius)) throw Error("disc radius must be >= 0");
  if (!(hole_radius >= 0.0) || !std::isfinite(hole_radius)) {
    throw Error("disc hole radius must be >= 0");
  }
}

void Disc::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  double denom = glm::dot(normal_, ray.direction);
  if (denom == 0.0) return;  // parallel to the disc's plane
  Vec3 o = ray.origin - center_;
  double t = -glm::dot(normal_, o) / denom;
  if (!std::isfinite(t) || !(t > tmin && t < tmax)) return;
  Vec3 q = o + t * ray.direction;
  // Remove the rounding left along the normal, so r is measured in the plane.
  q -= glm::dot(q, normal_) * normal_;
  double r2 = glm::dot(q, q);
  if (r2 >= hole_radius_ * hole_radius_ && r2 <= radius_ * radius_) {
    out.push_back({t, 0, 0.0, 0.0});
  }
}

bool Disc::inside(const Vec3& p) const {
  return glm::dot(normal_, p - center_) < 0.0;
}

Vec3 Disc::normal(const Vec3& /*p*/, const LocalCrossing& /*c*/) const {
  return normal_;
}

Bounds Disc::bounds() const {
  Vec3 extent;
  for (int i = 0; i < 3; ++i) {
    extent[i] = radius_ * std::sqrt(std::max(0.0, 1.0 - normal_[i] * normal_[i]));
  }
  return {center_ - extent, center_ + extent};
}

void check(const DiscDesc& d) {
  require_positive(d.radius, "disc radius");
  require_disc_normal(d.normal);
}

std::unique_ptr<Shape> make_shape(const DiscDesc& d) {
  check(d);
  return std::make_unique<Disc>(d.center, d.normal, d.radius, d.hole_radius);
}

bool tessellate(const DiscDesc& d, const TessellateOptions& o, TriMesh& m, std::string& /*note*/) {
  check(d);
  TriMesh part;
  revolve(part, refine({{d.radius, 0.0}, {std::max(0.0, d.hole_radius), 0.0}}, fine_splits(o)), circle_segments(o.detail));
  append_moved(m, std::move(part), frame_to(d.center, d.normal));
  return true;
}

int crossing_bound(const DiscDesc&) { return 1; }

}  // namespace lucent
