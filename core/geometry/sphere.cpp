// Sphere intersection, inside test, normal and uv; and the stable quadratic
// solver shared by the quadric shapes. See sphere.h for the conventions.
#include "core/geometry/sphere.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/base/error.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"

namespace lucent {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// a + b = sum + error exactly (Knuth's TwoSum).
double two_sum(double a, double b, double& error) {
  double sum = a + b;
  double bb = sum - a;
  error = (a - (sum - bb)) + (b - bb);
  return sum;
}

// The rounding error of sum = a + b (as two_sum gives it).
double two_sum_error(double a, double b, double sum) {
  double bb = sum - a;
  return (a - (sum - bb)) + (b - bb);
}

// x . y with the products split exactly (fma) and the sum compensated
// (Ogita, Rump and Oishi's Dot2): as if computed in twice the precision.
double dot2(const Vec3& x, const Vec3& y) {
  double sum = 0.0, error = 0.0;
  for (int i = 0; i < 3; ++i) {
    double p = x[i] * y[i];
    double pe = std::fma(x[i], y[i], -p);
    double se;
    sum = two_sum(sum, p, se);
    error += pe + se;
  }
  return sum + error;
}

// |v|^2 - r^2 in twice the precision (v = hi + lo, lo the rounding error of
// hi): the plain dot(v, v) - r * r keeps nothing but the last digits when |v|
// is large and close to r.
double length2_minus_square(const Vec3& hi, const Vec3& lo, double r) {
  double sum = 0.0, error = 0.0;
  auto add = [&](double p, double pe) {
    double se;
    sum = two_sum(sum, p, se);
    error += pe + se;
  };
  for (int i = 0; i < 3; ++i) add(hi[i] * hi[i], std::fma(hi[i], hi[i], -(hi[i] * hi[i])));
  add(-(r * r), -std::fma(r, r, -(r * r)));
  return sum + (error + 2.0 * glm::dot(hi, lo) + glm::dot(lo, lo));
}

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
  // oc = origin - center exactly, as oc + oc_lo: for a ground sphere of
  // radius 1e7 seen from 1e-2 above it, the rounding of origin - center alone
  // (1e-9) puts the hit 1e-7 (relative) off along a grazing ray, far below
  // it by more than the spawned shadow ray's offset (acne on the ground).
  // With oc exact and h and c in twice the precision, the hit carries the
  // rounding error of its own coordinates only.
  // (oc itself is the plain difference, TwoSum's sum; the cheap miss test
  // shares it and a before the exact part is computed.)
  Vec3 oc = ray.origin - center_;
  double a = glm::dot(d, d);
  if (a == 0.0) return;
  if (clear_miss(oc, d, a, tmin)) return;
  Vec3 oc_lo;
  for (int i = 0; i < 3; ++i) oc_lo[i] = two_sum_error(ray.origin[i], -center_[i], oc[i]);
  double h = dot2(oc, d) + glm::dot(oc_lo, d);
  double c = length2_minus_square(oc, oc_lo, radius_);
  // The discriminant from the closest approach: h^2 - a c = a (r^2 - |perp|^2),
  // where perp is the offset of the ray's closest point from the centre. This
  // stays accurate for a far-away small sphere, where h^2 - a c cancels badly.
  Vec3 perp = (oc - (h / a) * d) + oc_lo;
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

bool Sphere::clear_miss(const Vec3& oc, const Vec3& d, double a, double tmin) const {
  // Plain double arithmetic, decided only where the exact path below would
  // decide the same with room to spare: its perp, h and c differ from these
  // by a few ulps of |oc|^2 (|d| = 1 scale), far below the margin of 1e-12
  // (about 4500 ulps) of |oc|^2 + r^2, which also covers its tangent band
  // (16 ulps of r (r + |oc|)). Out of a sane range of a the test stays out.
  if (!(a > 1e-100 && a < 1e100)) return false;
  double h = glm::dot(oc, d);
  double oc2 = glm::dot(oc, oc);
  double r2 = radius_ * radius_;
  double margin = 1e-12 * (oc2 + r2);
  // Outside and heading away: both roots are negative.
  if (tmin >= 0.0 && oc2 - r2 > margin && h > 0.0 && h * h > 1e-24 * (a * oc2)) return true;
  // The line's closest approach clears the sphere: no root at all.
  Vec3 perp = oc - (h / a) * d;
  return glm::dot(perp, perp) - r2 > margin;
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

void check(const SphereDesc& d) { require_positive(d.radius, "sphere radius"); }

std::unique_ptr<Shape> make_shape(const SphereDesc& d) {
  check(d);
  return std::make_unique<Sphere>(d.center, d.radius);
}

bool tessellate(const SphereDesc& d, const TessellateOptions& o, TriMesh& m, std::string& /*note*/) {
  check(d);
  int segs = circle_segments(o.detail);
  int rows = segs / 2;
  Profile prof;
  for (int j = 0; j <= rows; ++j) {
    double th = kPi * double(j) / double(rows);
    double r = (j == 0 || j == rows) ? 0.0 : d.radius * std::sin(th);
    prof.push_back(Vec2(r, -d.radius * std::cos(th)));
  }
  TriMesh part;
  revolve(part, prof, segs);
  append_moved(m, std::move(part), Transform::translate(d.center));
  return true;
}

int crossing_bound(const SphereDesc&) { return 2; }

}  // namespace lucent
