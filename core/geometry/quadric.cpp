// Quadric intersection, inside test and normal. See quadric.h.
#include "core/geometry/quadric.h"

#include <cmath>

#include "core/base/error.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"
#include <algorithm>
#include "core/mesh/polygonize.h"

namespace lucent {

namespace {

bool finite3(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Quadric::Quadric(const Vec3& square, const Vec3& mixed, const Vec3& linear, double constant)
    : square_(square), mixed_(mixed), linear_(linear), constant_(constant) {
  if (!finite3(square) || !finite3(mixed) || !finite3(linear) || !std::isfinite(constant))
    throw Error("quadric coefficients must be finite");
  if (square == Vec3(0.0) && mixed == Vec3(0.0) && linear == Vec3(0.0))
    throw Error("quadric has no x, y or z terms");
}

double Quadric::value(const Vec3& p) const {
  return p.x * (square_.x * p.x + mixed_.x * p.y + mixed_.y * p.z + linear_.x) +
         p.y * (square_.y * p.y + mixed_.z * p.z + linear_.y) + p.z * (square_.z * p.z + linear_.z) +
         constant_;
}

void Quadric::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  const Vec3& o = ray.origin;
  const Vec3& d = ray.direction;
  const double A = square_.x, B = square_.y, C = square_.z;
  const double D = mixed_.x, E = mixed_.y, F = mixed_.z;
  // value(o + t d) = a t^2 + 2 b t + c.
  double a = d.x * (A * d.x + D * d.y + E * d.z) + d.y * (B * d.y + F * d.z) + d.z * C * d.z;
  double b = d.x * (A * o.x + 0.5 * (D * o.y + E * o.z + linear_.x)) +
             d.y * (B * o.y + 0.5 * (D * o.x + F * o.z + linear_.y)) +
             d.z * (C * o.z + 0.5 * (E * o.x + F * o.y + linear_.z));
  double c = value(o);
  auto push = [&](double t) {
    if (std::isfinite(t) && t > tmin && t < tmax) out.push_back({t, 0, 0.0, 0.0});
  };
  if (a == 0.0) {
    if (b != 0.0) push(-0.5 * c / b);
    return;
  }
  double disc = b * b - a * c;
  if (!(disc > 0.0)) return;  // touching counts as a miss, as in POV-Ray
  // The stable pair: q = -(b + sign(b) sqrt(disc)); roots q / a and c / q.
  double q = -(b + std::copysign(std::sqrt(disc), b));
  double t1 = q / a, t2 = q != 0.0 ? c / q : -t1;
  if (t1 > t2) std::swap(t1, t2);
  push(t1);
  push(t2);
}

bool Quadric::inside(const Vec3& p) const { return value(p) <= 0.0; }

Vec3 Quadric::normal(const Vec3& p, const LocalCrossing& /*c*/) const {
  const double A = square_.x, B = square_.y, C = square_.z;
  const double D = mixed_.x, E = mixed_.y, F = mixed_.z;
  Vec3 g(2.0 * A * p.x + D * p.y + E * p.z + linear_.x, D * p.x + 2.0 * B * p.y + F * p.z + linear_.y,
         E * p.x + F * p.y + 2.0 * C * p.z + linear_.z);
  double len = glm::length(g);
  return len > 0.0 ? g / len : Vec3(1.0, 0.0, 0.0);
}

void check(const QuadricDesc&) {}

std::unique_ptr<Shape> make_shape(const QuadricDesc& d) {
  return std::make_unique<Quadric>(d.square, d.mixed, d.linear, d.constant);
}

bool tessellate(const QuadricDesc& d, const TessellateOptions& o, TriMesh& m, std::string& note) {
  if (!o.region.finite() || o.region.empty()) return note = "quadric skipped (nothing bounds it)", false;
  Quadric q(d.square, d.mixed, d.linear, d.constant);
  polygonize([&](const Vec3& p) { return q.value(p); }, o.region, std::min(256, 64 * o.detail), m);
  note = "quadric polygonized within the scene's bounds";
  return true;
}

int crossing_bound(const QuadricDesc&) { return 2; }

}  // namespace lucent
