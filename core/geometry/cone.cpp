// Cone intersection (slanted side quadric plus cap discs), inside test, normal
// and bounds. See cone.h for the face ids and conventions.
#include "core/geometry/cone.h"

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
// POV-Ray's EPSILON, the slack of its cone inside test.
constexpr double kInsideTolerance = 1e-10;

}  // namespace

Cone::Cone(const Vec3& base, double base_radius, const Vec3& cap, double cap_radius, bool open)
    : base_(base), cap_(cap), base_radius_(base_radius), cap_radius_(cap_radius), open_(open) {
  if (!is_finite(base) || !is_finite(cap)) throw Error("cone end points must be finite");
  if (!(base_radius >= 0.0) || !(cap_radius >= 0.0) || !std::isfinite(base_radius) ||
      !std::isfinite(cap_radius)) {
    throw Error("cone radii must be >= 0");
  }
  Vec3 axis = cap - base;
  length_ = glm::length(axis);
  if (!(length_ > 0.0)) throw Error("degenerate cone: base and cap coincide");
  axis_ = axis / length_;
  slope_ = (cap_radius - base_radius) / length_;
}

void Cone::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  if (base_radius_ == 0.0 && cap_radius_ == 0.0) return;
  // Origin (relative to base) and direction split along (z) and across (p)
  // the axis.
  Vec3 o = ray.origin - base_;
  double oz = glm::dot(o, axis_);
  double dz = glm::dot(ray.direction, axis_);
  Vec3 op = o - oz * axis_;
  Vec3 dp = ray.direction - dz * axis_;

  LocalCrossing found[4];
  int n = 0;

  // Side: |op + t dp|^2 = (rho + kappa t)^2, with the radius along the ray
  // rho + kappa t. As a quadratic a t^2 + 2 h t + c = 0 (a may be zero when
  // the ray runs parallel to a generating line, or negative).
  double rho = radius_at(oz);
  double kappa = slope_ * dz;
  double a = glm::dot(dp, dp) - kappa * kappa;
  double h = glm::dot(op, dp) - rho * kappa;
  double c = glm::dot(op, op) - rho * rho;
  double disc = accurate_discriminant(a, h, c);
  // A bound on the rounding in a, h and c carried into h^2 - a c; below it
  // the ray counts as tangent.
  double op_len = glm::length(op), dp_len = glm::length(dp);
  double tol = 8.0 * kEps *
               (2.0 * std::abs(h) * (op_len * dp_len + std::abs(rho * kappa)) +
                std::abs(c) * (dp_len * dp_len + kappa * kappa) +
                std::abs(a) * (op_len * op_len + rho * rho));
  double roots[2];
  int m = stable_quadratic_roots(a, h, c, disc, tol, roots);
  for (int i = 0; i < m; ++i) {
    double z = oz + roots[i] * dz;
    // The range [0, length] also rules out the mirrored nappe of the double
    // cone. With a cap disc at an end, the rim belongs to the disc.
    bool above_base = has_base_cap() ? z > 0.0 : z >= 0.0;
    bool below_top = has_top_cap() ? z < length_ : z <= length_;
    if (above_base && below_top) found[n++] = {roots[i], 0, 0.0, 0.0};
  }

  // Cap discs at z = 0 and z = length.
  if (dz != 0.0) {
    for (int cap = 0; cap < 2; ++cap) {
      if (!(cap == 0 ? has_base_cap() : has_top_cap())) continue;
      double t = ((cap == 0 ? 0.0 : length_) - oz) / dz;
      if (!std::isfinite(t)) continue;
      double r = cap == 0 ? base_radius_ : cap_radius_;
      Vec3 q = op + t * dp;
      if (glm::dot(q, q) <= r * r) found[n++] = {t, 1 + cap, 0.0, 0.0};
    }
  }

  for (int i = 1; i < n; ++i) {
    for (int j = i; j > 0 && found[j].t < found[j - 1].t; --j) std::swap(found[j], found[j - 1]);
  }
  for (int i = 0; i < n; ++i) {
    if (found[i].t > tmin && found[i].t < tmax) out.push_back(found[i]);
  }
}

bool Cone::inside(const Vec3& p) const {
  double offset = open_ ? kInsideTolerance : -kInsideTolerance;
  double big = std::max(base_radius_, cap_radius_);
  Vec3 v = p - base_;
  double z = glm::dot(v, axis_);
  Vec3 across = v - z * axis_;
  double r = radius_at(z);
  return glm::dot(across, across) - r * r <= offset * big * big && z >= -offset * length_ &&
         z <= length_ * (1.0 + offset);
}

Vec3 Cone::normal(const Vec3& p, const LocalCrossing& c) const {
  if (c.face == 1) return -axis_;
  if (c.face == 2) return axis_;
  // The gradient of |across|^2 - radius(z)^2 on the surface, where |across|
  // equals the radius: the radial direction tilted back by the slope.
  Vec3 v = p - base_;
  Vec3 across = v - glm::dot(v, axis_) * axis_;
  double len = glm::length(across);
  if (len == 0.0) return slope_ > 0.0 ? -axis_ : axis_;  // the apex: point along the axis
  return glm::normalize(across / len - slope_ * axis_);
}

Bounds Cone::bounds() const {
  // The frustum is the convex hull of its two end discs; a disc of radius r
  // with unit normal w spans r sqrt(1 - w_i^2) along axis i.
  Vec3 f;
  for (int i = 0; i < 3; ++i) f[i] = std::sqrt(std::max(0.0, 1.0 - axis_[i] * axis_[i]));
  Bounds b{base_ - base_radius_ * f, base_ + base_radius_ * f};
  b.extend(Bounds{cap_ - cap_radius_ * f, cap_ + cap_radius_ * f});
  return b;
}

void check(const ConeDesc& d) {
  if (d.base == d.cap) throw Error("cone base and cap points coincide");
  if (d.base_radius < 0.0 || d.cap_radius < 0.0 || (d.base_radius == 0.0 && d.cap_radius == 0.0))
    throw Error("cone radii must be non-negative and not both zero");
}

std::unique_ptr<Shape> make_shape(const ConeDesc& d) {
  check(d);
  return std::make_unique<Cone>(d.base, d.base_radius, d.cap, d.cap_radius, d.open);
}

bool tessellate(const ConeDesc& d, const TessellateOptions& o, TriMesh& m, std::string& /*note*/) {
  check(d);
  add_cone_frustum(d.base, d.base_radius, d.cap, d.cap_radius, d.open, circle_segments(o.detail), fine_splits(o), m);
  return true;
}

int crossing_bound(const ConeDesc&) { return 4; }

}  // namespace lucent
