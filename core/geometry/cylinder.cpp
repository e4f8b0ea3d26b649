// Cylinder intersection (side quadric plus cap discs), inside test, normal and
// bounds. See cylinder.h for the face ids and conventions.
#include "core/geometry/cylinder.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/base/error.h"
#include "core/geometry/sphere.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"

namespace lucent {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// POV-Ray's EPSILON, the slack of its cylinder inside test (in units of the
// radius across and of the length along the axis).
constexpr double kInsideTolerance = 1e-10;

// Any unit vector perpendicular to the unit vector w.
Vec3 any_perpendicular(const Vec3& w) {
  Vec3 helper = std::abs(w.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
  return glm::normalize(glm::cross(w, helper));
}

}  // namespace

Cylinder::Cylinder(const Vec3& base, const Vec3& cap, double radius, bool open)
    : base_(base), cap_(cap), radius_(radius), open_(open) {
  if (!is_finite(base) || !is_finite(cap)) throw Error("cylinder end points must be finite");
  if (!(radius >= 0.0) || !std::isfinite(radius)) throw Error("cylinder radius must be >= 0");
  Vec3 axis = cap - base;
  length_ = glm::length(axis);
  if (!(length_ > 0.0)) throw Error("degenerate cylinder: base and cap coincide");
  axis_ = axis / length_;
}

void Cylinder::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  if (radius_ == 0.0) return;
  const double r2 = radius_ * radius_;
  // Split origin (relative to base) and direction into the part along the
  // axis (z) and the part across it (p).
  Vec3 o = ray.origin - base_;
  double oz = glm::dot(o, axis_);
  double dz = glm::dot(ray.direction, axis_);
  Vec3 op = o - oz * axis_;
  Vec3 dp = ray.direction - dz * axis_;

  LocalCrossing found[4];
  int n = 0;

  // Side: |op + t dp|^2 = r^2, a circle problem across the axis, solved like
  // the sphere (discriminant from the closest approach to the axis).
  double a = glm::dot(dp, dp);
  if (a > 0.0) {
    double h = glm::dot(op, dp);
    double c = glm::dot(op, op) - r2;
    Vec3 perp = op - (h / a) * dp;
    double disc_over_a = r2 - glm::dot(perp, perp);
    double tol_over_a = 16.0 * kEps * radius_ * (radius_ + glm::length(op));
    double roots[2];
    int m = stable_quadratic_roots(a, h, c, a * disc_over_a, a * tol_over_a, roots);
    for (int i = 0; i < m; ++i) {
      double z = oz + roots[i] * dz;
      // With caps, the rim belongs to the cap so that it is crossed only once.
      bool on_side = open_ ? (z >= 0.0 && z <= length_) : (z > 0.0 && z < length_);
      if (on_side) found[n++] = {roots[i], 0, 0.0, 0.0};
    }
  }

  // Caps: the planes z = 0 and z = length, within the radius.
  if (!open_ && dz != 0.0) {
    for (int cap = 0; cap < 2; ++cap) {
      double t = ((cap == 0 ? 0.0 : length_) - oz) / dz;
      if (!std::isfinite(t)) continue;
      Vec3 q = op + t * dp;
      if (glm::dot(q, q) <= r2) found[n++] = {t, 1 + cap, 0.0, 0.0};
    }
  }

  // At most four candidates: an insertion sort keeps them in increasing t.
  for (int i = 1; i < n; ++i) {
    for (int j = i; j > 0 && found[j].t < found[j - 1].t; --j) std::swap(found[j], found[j - 1]);
  }
  for (int i = 0; i < n; ++i) {
    if (found[i].t > tmin && found[i].t < tmax) out.push_back(found[i]);
  }
}

bool Cylinder::inside(const Vec3& p) const {
  double offset = open_ ? kInsideTolerance : -kInsideTolerance;
  Vec3 v = p - base_;
  double z = glm::dot(v, axis_);
  Vec3 across = v - z * axis_;
  return glm::dot(across, across) <= radius_ * radius_ * (1.0 + offset) && z >= -offset * length_ &&
         z <= length_ * (1.0 + offset);
}

Vec3 Cylinder::normal(const Vec3& p, const LocalCrossing& c) const {
  if (c.face == 1) return -axis_;
  if (c.face == 2) return axis_;
  Vec3 v = p - base_;
  Vec3 across = v - glm::dot(v, axis_) * axis_;
  double len = glm::length(across);
  if (len == 0.0) return any_perpendicular(axis_);  // on the axis: not a side point
  return across / len;
}

Bounds Cylinder::bounds() const {
  // A disc of radius r with unit normal w spans r sqrt(1 - w_i^2) along axis i.
  Vec3 extent;
  for (int i = 0; i < 3; ++i) {
    extent[i] = radius_ * std::sqrt(std::max(0.0, 1.0 - axis_[i] * axis_[i]));
  }
  return {glm::min(base_, cap_) - extent, glm::max(base_, cap_) + extent};
}

void check(const CylinderDesc& d) {
  require_positive(d.radius, "cylinder radius");
  if (d.base == d.cap) throw Error("cylinder base and cap points coincide");
}

std::unique_ptr<Shape> make_shape(const CylinderDesc& d) {
  check(d);
  return std::make_unique<Cylinder>(d.base, d.cap, d.radius, d.open);
}

bool tessellate(const CylinderDesc& d, const TessellateOptions& o, TriMesh& m, std::string& /*note*/) {
  check(d);
  add_cone_frustum(d.base, d.radius, d.cap, d.radius, d.open, circle_segments(o.detail), fine_splits(o), m);
  return true;
}

int crossing_bound(const CylinderDesc&) { return 4; }

}  // namespace lucent
