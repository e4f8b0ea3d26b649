// Plane intersection, inside test and normal. See plane.h for the conventions.
#include "core/geometry/plane.h"

#include <cmath>

#include "core/base/error.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"
#include <cstdio>

namespace lucent {

namespace {

// POV-Ray's EPSILON, the slack of its plane inside test.
constexpr double kInsideTolerance = 1e-10;

}  // namespace

Plane::Plane(const Vec3& normal, double distance) {
  require_plane_normal(normal);
  double len = glm::length(normal);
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

void check(const PlaneDesc& d) { require_plane_normal(d.normal); }

std::unique_ptr<Shape> make_shape(const PlaneDesc& d) {
  check(d);
  return std::make_unique<Plane>(d.normal, d.distance);
}

bool tessellate(const PlaneDesc& d, const TessellateOptions& o, TriMesh& m, std::string& note) {
  check(d);
  Vec3 n = glm::normalize(d.normal);
  double h = o.plane_half_size;
  Vec3 c = o.plane_center - n * (glm::dot(o.plane_center, n) - d.distance / glm::length(d.normal));
  int g = std::max(1, o.plane_grid);
  TriMesh part;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      double x0 = -h + 2.0 * h * i / g, x1 = -h + 2.0 * h * (i + 1) / g;
      double z0 = -h + 2.0 * h * j / g, z1 = -h + 2.0 * h * (j + 1) / g;
      add_flat(part, {{x0, 0.0, z0}, {x0, 0.0, z1}, {x1, 0.0, z1}, {x1, 0.0, z0}}, Vec3(0.0, 1.0, 0.0));
    }
  append_moved(m, std::move(part), frame_to(c, n));
  char buf[64];
  std::snprintf(buf, sizeof buf, "plane: a finite square of half size %.4g", h);
  note = buf;
  return true;
}

int crossing_bound(const PlaneDesc&) { return 1; }

}  // namespace lucent
