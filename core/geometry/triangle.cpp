// Triangle intersection in double precision; see triangle.h.
#include "core/geometry/triangle.h"

#include <cmath>
#include <limits>
#include <utility>
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"

namespace lucent {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Rays closer to the triangle's plane than this (the sine of the angle
// between ray and plane) are treated as parallel and miss.
constexpr double kParallelSine = 1e-12;

}  // namespace

Triangle::Triangle(const Vec3& p0, const Vec3& p1, const Vec3& p2) : p_{p0, p1, p2} {
  Vec3 e1 = p1 - p0, e2 = p2 - p0;
  Vec3 cross = glm::cross(e1, e2);
  double area2 = glm::length(cross);
  // Collinear within rounding: |e1 x e2| is then a few ulps of |e1| |e2|.
  double scale = glm::length(e1) * glm::length(e2);
  degenerate_ = !is_finite(p0) || !is_finite(p1) || !is_finite(p2) || !(area2 > 4.0 * kEps * scale);
  // POV-Ray: (p0 - p1) x (p2 - p1) = e2 x e1 = -(e1 x e2).
  if (!degenerate_) face_normal_ = -cross / area2;
}

bool Triangle::hit(const Ray& ray, double tmin, double tmax, LocalCrossing& c) const {
  if (degenerate_) return false;
  const Vec3& d = ray.direction;
  if (!(std::abs(glm::dot(face_normal_, d)) > kParallelSine * glm::length(d))) return false;

  // Watertight test (Woop, Benthin and Wald, JCGT 2013) in double: shear the
  // vertices, relative to the origin, so the ray runs along +z through (0, 0).
  // Each 2D edge function depends only on that edge's two vertices and
  // changes sign exactly when the edge is reversed, so neighbours sharing an
  // edge can never both miss a ray through it.
  int kz = std::abs(d.x) > std::abs(d.y) ? (std::abs(d.x) > std::abs(d.z) ? 0 : 2)
                                         : (std::abs(d.y) > std::abs(d.z) ? 1 : 2);
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (d[kz] < 0.0) std::swap(kx, ky);  // keep the winding
  const double sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = 1.0 / d[kz];
  const Vec3 a = p_[0] - ray.origin, b = p_[1] - ray.origin, cc = p_[2] - ray.origin;
  const double ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
  const double bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
  const double cx = cc[kx] - sx * cc[kz], cy = cc[ky] - sy * cc[kz];
  // Edge functions; u0 is opposite p0 (its weight), u1 opposite p1, u2 opposite p2.
  const double u0 = cx * by - cy * bx;
  const double u1 = ax * cy - ay * cx;
  const double u2 = bx * ay - by * ax;
  // Inclusive edges: a zero edge value counts as inside.
  if ((u0 < 0.0 || u1 < 0.0 || u2 < 0.0) && (u0 > 0.0 || u1 > 0.0 || u2 > 0.0)) return false;
  const double det = u0 + u1 + u2;
  if (det == 0.0) return false;
  const double t_scaled = u0 * (sz * a[kz]) + u1 * (sz * b[kz]) + u2 * (sz * cc[kz]);
  const double inv = 1.0 / det;
  const double t = t_scaled * inv;
  if (!(t > tmin && t < tmax)) return false;
  c = {t, 0, u1 * inv, u2 * inv};
  return true;
}

void Triangle::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  LocalCrossing c;
  if (hit(ray, tmin, tmax, c)) out.push_back(c);
}

bool Triangle::inside(const Vec3& /*p*/) const {
  return false;
}

Vec3 Triangle::normal(const Vec3& /*p*/, const LocalCrossing& /*c*/) const {
  return face_normal_;
}

Bounds Triangle::bounds() const {
  Bounds b;
  if (degenerate_) return b;
  for (const Vec3& p : p_) b.extend(p);
  return b;
}

void check(const TriangleDesc&) {}

std::unique_ptr<Shape> make_shape(const TriangleDesc& d) {
  return std::make_unique<Triangle>(d.p[0], d.p[1], d.p[2]);
}

bool tessellate(const TriangleDesc& d, const TessellateOptions& /*o*/, TriMesh& m, std::string& note) {
  Vec3 n = glm::cross(d.p[1] - d.p[0], d.p[2] - d.p[0]);
  if (!(glm::length(n) > 0.0)) return note = "degenerate triangle skipped", false;
  uint32_t b = uint32_t(m.positions.size());
  m.positions.insert(m.positions.end(), {d.p[0], d.p[1], d.p[2]});
  m.normals.resize(m.positions.size(), glm::normalize(n));
  m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
  return true;
}

int crossing_bound(const TriangleDesc&) { return 1; }

}  // namespace lucent
