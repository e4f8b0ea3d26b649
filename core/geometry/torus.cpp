// Torus intersection (a well-conditioned quartic), inside test, normal and uv;
// see torus.h.
#include "core/geometry/torus.h"

#include <algorithm>
#include <cmath>

#include "core/math/polynomial.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"

namespace lucent {

namespace {

// Relative widening of the bounding sphere and slab, so that a root exactly on
// the bounds (a ray grazing the outer equator or the top circle) is not lost
// to rounding in the clip. Any real root inside the widened piece is a real
// crossing, so the margin never adds false hits.
constexpr double kClipMargin = 1e-7;

}  // namespace

Torus::Torus(double major, double minor)
    : major_(major),
      minor_(minor),
      degenerate_(!(major > 0.0) || !(minor > 0.0) || !std::isfinite(major) ||
                  !std::isfinite(minor)) {}

void Torus::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  if (degenerate_) return;
  double len = glm::length(ray.direction);
  if (!(len > 0.0) || !std::isfinite(len)) return;
  const Vec3 o = ray.origin;
  const Vec3 d = ray.direction / len;  // unit; the arc length s along it is t * len

  // Piece of the ray inside the bounding sphere (from the closest approach,
  // which avoids the cancellation of |o|^2 - radius^2 for distant origins).
  double outer = (major_ + minor_) * (1.0 + kClipMargin);
  double b = glm::dot(o, d);
  Vec3 closest = o - b * d;
  double h2 = outer * outer - glm::dot(closest, closest);
  if (h2 < 0.0) return;
  double h = std::sqrt(h2);
  double s0 = -b - h, s1 = -b + h;

  // ... and inside the slab |y| <= r, which is much tighter for thin tori and
  // for rays along the axis.
  double half = minor_ * (1.0 + kClipMargin);
  if (d.y != 0.0) {
    double a0 = (-half - o.y) / d.y, a1 = (half - o.y) / d.y;
    if (a0 > a1) std::swap(a0, a1);
    s0 = std::max(s0, a0);
    s1 = std::min(s1, a1);
  } else if (std::abs(o.y) > half) {
    return;
  }
  // ... and inside the caller's range. A root the solver puts exactly on an
  // end taken from that range is a point at tmin or tmax within rounding (a
  // secondary ray leaving the surface), which the strict range excludes.
  bool lo_is_caller = tmin * len >= s0, hi_is_caller = tmax * len <= s1;
  s0 = std::max(s0, tmin * len);
  s1 = std::min(s1, tmax * len);
  if (!(s0 <= s1)) return;

  // Re-centre: the quartic in sigma = s - mid has its origin inside the
  // bounds, so every coefficient is of the torus' own scale.
  double mid = 0.5 * (s0 + s1);
  Vec3 p = o + mid * d;
  double big2 = major_ * major_, small2 = minor_ * minor_;
  double rho2 = p.x * p.x + p.z * p.z;
  double rho = std::sqrt(rho2);
  double k1 = glm::dot(p, p) + big2 - small2;
  double k2 = glm::dot(p, d);
  double y2 = p.y * p.y;
  // (|q|^2 + R^2 - r^2)^2 - 4 R^2 (qx^2 + qz^2) with q = p + sigma d, |d| = 1,
  // expanded in powers of sigma. The constant term is the implicit function at
  // p, written in its factored form, exact to rounding near the surface.
  double c[5];
  c[4] = 1.0;
  c[3] = 4.0 * k2;
  c[2] = 4.0 * k2 * k2 + 2.0 * k1 - 4.0 * big2 * (d.x * d.x + d.z * d.z);
  c[1] = 4.0 * k1 * k2 - 8.0 * big2 * (p.x * d.x + p.z * d.z);
  double inner_factor = (rho - major_) * (rho - major_) + y2 - small2;
  double outer_factor = (rho + major_) * (rho + major_) + y2 - small2;
  c[0] = inner_factor * outer_factor;

  double roots[4];
  const double lo = s0 - mid, hi = s1 - mid;
  int n = solve_polynomial(c, 4, lo, hi, roots);
  for (int i = 0; i < n; ++i) {
    if ((lo_is_caller && roots[i] == lo) || (hi_is_caller && roots[i] == hi)) continue;
    double t = (mid + roots[i]) / len;
    if (t > tmin && t < tmax) out.push_back({t, 0, 0.0, 0.0});
  }
}

bool Torus::inside(const Vec3& p) const {
  if (degenerate_) return false;
  double rho = std::sqrt(p.x * p.x + p.z * p.z);
  double dr = rho - major_;
  return dr * dr + p.y * p.y <= minor_ * minor_;
}

Vec3 Torus::normal(const Vec3& p, const LocalCrossing& /*c*/) const {
  double rho = std::sqrt(p.x * p.x + p.z * p.z);
  Vec3 n = p;
  // Away from the axis: from the nearest core-circle point to p. On the axis
  // (only a spindle torus, R < r, reaches it) the radial direction is
  // undefined and p itself is used, as POV-Ray does.
  if (rho > 1e-12 * major_) n -= Vec3(p.x, 0.0, p.z) * (major_ / rho);
  double len = glm::length(n);
  if (!(len > 0.0)) return {0.0, 1.0, 0.0};
  return n / len;
}

Bounds Torus::bounds() const {
  if (degenerate_) return Bounds{};
  double outer = major_ + minor_;
  return {Vec3(-outer, -minor_, -outer), Vec3(outer, minor_, outer)};
}

Vec2 Torus::uv(const Vec3& p, const LocalCrossing& /*c*/) const {
  // u: the angle around y (POV-Ray's orientation): 0 at -x, 0.25 at +z, 0.5
  // at +x, 0.75 at -z. v: the angle around the tube: 0.5 on the outer equator,
  // 0.75 on top, 0 (or 1) on the inner equator.
  double u = 1.0 - (std::atan2(p.z, p.x) + kPi) / (2.0 * kPi);
  double rho = std::sqrt(p.x * p.x + p.z * p.z);
  double v = (std::atan2(p.y, rho - major_) + kPi) / (2.0 * kPi);
  return {u, v};
}

void check(const TorusDesc& d) {
  require_positive(d.major, "torus major radius");
  require_positive(d.minor, "torus minor radius");
}

std::unique_ptr<Shape> make_shape(const TorusDesc& d) {
  check(d);
  return std::make_unique<Torus>(d.major, d.minor);
}

bool tessellate(const TorusDesc& d, const TessellateOptions& o, TriMesh& m, std::string& /*note*/) {
  check(d);
  int segs = circle_segments(o.detail);
  int tube = std::max(8, segs / 2);
  Profile prof;
  for (int k = 0; k < tube; ++k) {
    double t = -kPi + 2.0 * kPi * double(k) / double(tube);
    prof.push_back(Vec2(d.major + d.minor * std::cos(t), d.minor * std::sin(t)));
  }
  revolve(m, prof, segs, true);
  return true;
}

int crossing_bound(const TorusDesc&) { return 4; }

}  // namespace lucent
