// Sphere: POV-Ray's `sphere { center, radius }` as an analytic shape, plus the
// numerically stable quadratic root finder that the other quadrics (cylinder,
// cone) share with it.
#pragma once

#include <cmath>
#include <utility>

#include "core/geometry/shape.h"

namespace lucent {

// Real roots of a t^2 + 2 h t + c = 0 (note the halved linear coefficient h),
// written in increasing order to roots[]; returns how many (0, 1 or 2).
// `disc` is the reduced discriminant h^2 - a c, which the caller computes in
// the most accurate form it has (for a sphere, from the ray's closest approach).
// |disc| <= tol counts as zero: the ray is tangent and gives one double root.
// The two distinct roots come from q = -(h + sign(h) sqrt(disc)) as q / a and
// c / q, so neither suffers cancellation. a may be zero (a linear equation) or
// negative (a cone); roots that come out non-finite are dropped.
// (Inline: it is on every quadric's hot path.)
inline int stable_quadratic_roots(double a, double h, double c, double disc, double tol, double roots[2]) {
  if (a == 0.0) {
    // Linear: 2 h t + c = 0.
    if (h == 0.0) return 0;
    double t = -c / (2.0 * h);
    if (!std::isfinite(t)) return 0;
    roots[0] = t;
    return 1;
  }
  if (std::abs(disc) <= tol) {
    double t = -h / a;
    if (!std::isfinite(t)) return 0;
    roots[0] = t;
    return 1;
  }
  if (disc < 0.0) return 0;
  double q = -(h + std::copysign(std::sqrt(disc), h));
  double t0 = q / a;
  double t1 = c / q;
  int n = 0;
  if (std::isfinite(t0)) roots[n++] = t0;
  if (std::isfinite(t1)) roots[n++] = t1;
  if (n == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
  return n;
}

// The discriminant h^2 - a c with one rounding error in total (Kahan's method
// with fused multiply-adds), for callers that have no better geometric form.
double accurate_discriminant(double a, double h, double c);

// A sphere. Face ids: 0 is the only face.
// inside(): strictly inside, |p - center| < radius (POV-Ray's Inside_Sphere).
// uv(): POV-Ray's uv_mapping for spheres: u is the longitude measured from +x
// towards +z, in [0, 1); v = 0.5 + asin(y) / pi, from 0 at the south pole to 1
// at the north pole (y up). Both are 0 at the centre itself.
class Sphere final : public Shape {
 public:
  // Throws Error when the radius is negative or not finite. A zero radius is
  // accepted and is never hit.
  Sphere(const Vec3& center, double radius);

  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  bool inside(const Vec3& p) const override;
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;
  bool inside_within_bounds() const override { return true; }
  Vec2 uv(const Vec3& p, const LocalCrossing& c) const override;

  const Vec3& center() const { return center_; }
  double radius() const { return radius_; }

 private:
  // True when a cheap plain-double test (oc = origin - centre, a = d . d)
  // proves the exact path finds no root in (tmin, inf): the line misses
  // clearly, or the sphere lies clearly behind an outside origin.
  bool clear_miss(const Vec3& oc, const Vec3& d, double a, double tmin) const;

  Vec3 center_;
  double radius_;
};

// The sphere module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const SphereDesc& d);
std::unique_ptr<Shape> make_shape(const SphereDesc& d);
bool tessellate(const SphereDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const SphereDesc& d);

}  // namespace lucent
