// Lathe and Sor intersection (profile polynomials against the re-centred
// ray), inside tests and normals; see lathe.h.
#include "core/geometry/lathe.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/base/error.h"
#include "core/math/polynomial.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"

namespace lucent {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

// out = a * b for cubics a, b (coefficients in increasing powers).
void multiply3(const double* a, const double* b, double* out) {
  for (int i = 0; i < 7; ++i) out[i] = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[i + j] += a[i] * b[j];
}

// The ray moved to its closest approach to the point c, with a unit
// direction: returns the shift (in unit-direction length) to add back.
double recentre(const Ray& ray, const Vec3& c, double len, Vec3& p, Vec3& d) {
  d = ray.direction / len;
  double k0 = glm::dot(c - ray.origin, d);
  p = ray.origin + k0 * d;
  return k0;
}

// Whether the (re-centred) ray passes farther from the y axis than radius r.
bool misses_axis_cylinder(const Vec3& p, const Vec3& d, double r) {
  double a = d.x * d.x + d.z * d.z;
  double axis_dist = std::abs(p.x * d.z - p.z * d.x);
  if (a > 0.0) axis_dist /= std::sqrt(a);
  return axis_dist > r * (1.0 + 1e-9);
}

// Whether the (re-centred, unit-direction) ray p + k d can meet the solid of
// revolution of a profile piece within the rectangle lo..hi (x the radius,
// y the height): some k must have its height in [lo.y, hi.y] and its squared
// distance from the axis in the squared radius range. POV-Ray's lathe tests
// each segment's bounding cylinder the same way. `pad` widens the ranges
// against rounding (the polynomial solve decides exactly).
bool meets_segment_ring(const Vec3& p, const Vec3& d, const Vec2& lo, const Vec2& hi, double pad) {
  const double ylo = lo.y - pad, yhi = hi.y + pad;
  double k0 = -kInfinity, k1 = kInfinity;
  if (d.y != 0.0) {
    k0 = (ylo - p.y) / d.y;
    k1 = (yhi - p.y) / d.y;
    if (k0 > k1) std::swap(k0, k1);
  } else if (p.y < ylo || p.y > yhi) {
    return false;
  }
  const double xlo = lo.x <= 0.0 && hi.x >= 0.0 ? 0.0 : std::min(std::abs(lo.x), std::abs(hi.x));
  const double xhi = std::max(std::abs(lo.x), std::abs(hi.x)) + pad;
  const double rlo2 = xlo > pad ? (xlo - pad) * (xlo - pad) : 0.0, rhi2 = xhi * xhi;
  // r^2(k) = a k^2 + 2 m k + p2, convex: its maximum over [k0, k1] is at an
  // end, its minimum at the vertex when that lies inside.
  const double a = d.x * d.x + d.z * d.z, m = d.x * p.x + d.z * p.z, p2 = p.x * p.x + p.z * p.z;
  auto r2 = [&](double k) { return (a * k + 2.0 * m) * k + p2; };
  double vertex = a > 0.0 ? -m / a : 0.0;
  double kv = std::clamp(vertex, k0, k1);
  if (!std::isfinite(kv)) return true;  // an unbounded range: leave it to the solve
  if (r2(kv) > rhi2) return false;
  if (std::isfinite(k0) && std::isfinite(k1) && std::max(r2(k0), r2(k1)) < rlo2) return false;
  return true;
}

void sort_from(LocalCrossings& out, size_t first) {
  std::sort(out.begin() + std::ptrdiff_t(first), out.end(),
            [](const LocalCrossing& a, const LocalCrossing& b) { return a.t < b.t; });
}

// Solves the 4x4 system m x = k by Gaussian elimination with partial pivoting.
bool solve4(double m[4][4], double k[4], double x[4]) {
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 4; ++r)
      if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
    if (m[pivot][col] == 0.0) return false;
    std::swap(m[pivot], m[col]);
    std::swap(k[pivot], k[col]);
    for (int r = col + 1; r < 4; ++r) {
      double f = m[r][col] / m[col][col];
      for (int c = col; c < 4; ++c) m[r][c] -= f * m[col][c];
      k[r] -= f * k[col];
    }
  }
  for (int r = 3; r >= 0; --r) {
    double s = k[r];
    for (int c = r + 1; c < 4; ++c) s -= m[r][c] * x[c];
    x[r] = s / m[r][r];
  }
  return true;
}

}  // namespace

// ---- Lathe ----------------------------------------------------------------

Lathe::Lathe(SplineKind kind, const std::vector<Vec2>& profile)
    : segments_(lathe_segments(kind, profile)) {
  r1_ = kInfinity;
  r2_ = 0.0;
  h1_ = kInfinity;
  h2_ = -kInfinity;
  for (const CubicSegment2& g : segments_) {
    r1_ = std::min(r1_, g.lo.x);
    r2_ = std::max({r2_, g.hi.x, -g.lo.x});
    h1_ = std::min(h1_, g.lo.y);
    h2_ = std::max(h2_, g.hi.y);
  }
}

void Lathe::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  double len = glm::length(ray.direction);
  if (!(len > 0.0) || !std::isfinite(len)) return;
  Vec3 p, d;
  double k0 = recentre(ray, Vec3(0.0, 0.5 * (h1_ + h2_), 0.0), len, p, d);
  // The ray's distance from the axis must not exceed the largest radius.
  if (misses_axis_cylinder(p, d, r2_)) return;
  const double r = d.x * d.x + d.z * d.z;
  const double m = d.x * p.x + d.z * p.z;
  const double dy2 = d.y * d.y;
  const double p2 = p.x * p.x + p.z * p.z;
  const size_t first = out.size();
  auto push = [&](double k, double s, size_t j) {
    double t = (k0 + k) / len;
    if (t > tmin && t < tmax) out.push_back({t, 0, s, double(j)});
  };
  // Rounding slack for the per-segment test: a millionth of the lathe's size.
  const double pad = 1e-6 * std::max({r2_, h2_ - h1_, std::abs(h1_), std::abs(h2_)});
  for (size_t j = 0; j < segments_.size(); ++j) {
    const CubicSegment2& g = segments_[j];
    if (!meets_segment_ring(p, d, g.lo, g.hi, pad)) continue;
    double xs[4] = {g.d.x, g.c.x, g.b.x, g.a.x};
    double qs[4] = {g.d.y - p.y, g.c.y, g.b.y, g.a.y};  // Y(s) - p.y
    if (std::abs(d.y) > kEpsilon) {
      // k = Q(s) / dy; dy^2 |p_xz + k d_xz|^2 = dy^2 X(s)^2 gives
      // r Q^2 + 2 dy m Q + dy^2 (p2 - X^2) = 0.
      double qq[7], xx[7];
      multiply3(qs, qs, qq);
      multiply3(xs, xs, xx);
      double c[7];
      for (int i = 0; i < 7; ++i) c[i] = r * qq[i] - dy2 * xx[i];
      for (int i = 0; i < 4; ++i) c[i] += 2.0 * d.y * m * qs[i];
      c[0] += dy2 * p2;
      double roots[6];
      int n = solve_polynomial(c, 6, 0.0, 1.0, roots);
      for (int i = 0; i < n; ++i) {
        double s = roots[i];
        double q = ((qs[3] * s + qs[2]) * s + qs[1]) * s + qs[0];
        push(q / d.y, s, j);
      }
    } else {
      // A horizontal ray: the heights where the profile meets it, then the
      // circle of that radius.
      double roots[3];
      int n = solve_polynomial(qs, 3, 0.0, 1.0, roots);
      for (int i = 0; i < n; ++i) {
        double s = roots[i];
        double x = g.at(s).x;
        double c[3] = {p2 - x * x, 2.0 * m, r};
        double ks[2];
        int nk = solve_polynomial(c, 2, -kInfinity, kInfinity, ks);
        for (int a = 0; a < nk; ++a) push(ks[a], s, j);
      }
    }
  }
  sort_from(out, first);
}

bool Lathe::inside(const Vec3& p) const {
  if (p.y < h1_ || p.y > h2_) return false;
  double r = std::sqrt(p.x * p.x + p.z * p.z);
  if (r < r1_ || r > r2_) return false;
  return count_crossings(segments_, Vec2(r, p.y)) & 1;
}

Vec3 Lathe::normal(const Vec3& p, const LocalCrossing& c) const {
  size_t j = size_t(c.v);
  double r2 = p.x * p.x + p.z * p.z;
  if (j >= segments_.size() || r2 <= kEpsilon) return {0.0, 1.0, 0.0};
  double r = std::sqrt(r2);
  Vec2 tan = segments_[j].tangent(c.u);
  Vec3 n(tan.y * p.x, -tan.x * r, tan.y * p.z);
  double l = glm::length(n);
  return l > 0.0 ? n / l : Vec3(0.0, 1.0, 0.0);
}

Bounds Lathe::bounds() const {
  return {Vec3(-r2_, h1_, -r2_), Vec3(r2_, h2_, r2_)};
}

// ---- Sor ------------------------------------------------------------------

Sor::Sor(const std::vector<Vec2>& pts, bool open) : open_(open) {
  require_sor_points(pts.size());
  r2_ = 0.0;
  h1_ = kInfinity;
  h2_ = -kInfinity;
  for (size_t i = 0; i + 3 < pts.size(); ++i) {
    const Vec2 *p0 = &pts[i], *p1 = &pts[i + 1], *p2 = &pts[i + 2], *p3 = &pts[i + 3];
    if (std::abs(p2->y - p0->y) < kEpsilon || std::abs(p3->y - p1->y) < kEpsilon)
      throw Error("incorrect point in surface of revolution (equal heights)");
    // r^2 through (y1, r1^2) and (y2, r2^2) with the slopes of the squared
    // radius from the neighbouring points.
    double k[4] = {p1->x * p1->x, p2->x * p2->x, 2.0 * p1->x * (p2->x - p0->x) / (p2->y - p0->y),
                   2.0 * p2->x * (p3->x - p1->x) / (p3->y - p1->y)};
    double m[4][4];
    for (int row = 0; row < 2; ++row) {
      double w = row == 0 ? p1->y : p2->y;
      double v[4] = {w * w * w, w * w, w, 1.0};
      double dv[4] = {3.0 * w * w, 2.0 * w, 1.0, 0.0};
      for (int c = 0; c < 4; ++c) {
        m[row][c] = v[c];
        m[row + 2][c] = dv[c];
      }
    }
    double x[4];
    if (!solve4(m, k, x)) throw Error("incorrect point in surface of revolution");
    for (double& v : x)
      if (std::abs(v) < kEpsilon) v = 0.0;
    Segment s{x[0], x[1], x[2], x[3], p1->y, p2->y, 0.0, 0.0};
    // Radius range: the ends and the extrema of r^2 inside.
    double lo = std::min(p1->x, p2->x), hi = std::max(p1->x, p2->x);
    double dc[3] = {s.c, 2.0 * s.b, 3.0 * s.a};
    double roots[2];
    int n = solve_polynomial(dc, 2, s.y0, s.y1, roots);
    for (int a = 0; a < n; ++a) {
      double y = roots[a];
      double v = std::sqrt(std::max(0.0, ((s.a * y + s.b) * y + s.c) * y + s.d));
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    s.r0 = lo;
    s.r1 = hi;
    r2_ = std::max(r2_, hi);
    h1_ = std::min(h1_, s.y0);
    h2_ = std::max(h2_, s.y1);
    segments_.push_back(s);
  }
  auto r2_at = [](const Segment& s, double y) { return ((s.a * y + s.b) * y + s.c) * y + s.d; };
  cap_r2_ = std::max(0.0, r2_at(segments_.back(), segments_.back().y1));
  base_r2_ = std::max(0.0, r2_at(segments_.front(), segments_.front().y0));
}

void Sor::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  double len = glm::length(ray.direction);
  if (!(len > 0.0) || !std::isfinite(len)) return;
  Vec3 p, d;
  double k0 = recentre(ray, Vec3(0.0, 0.5 * (h1_ + h2_), 0.0), len, p, d);
  if (misses_axis_cylinder(p, d, r2_)) return;
  double a = d.x * d.x + d.z * d.z;
  const size_t first = out.size();
  auto push = [&](double k, int face, size_t j) {
    double t = (k0 + k) / len;
    if (t > tmin && t < tmax) out.push_back({t, face, 0.0, double(j)});
  };
  if (!open_ && std::abs(d.y) > kEpsilon) {
    const double heights[2] = {h1_, h2_}, radii2[2] = {base_r2_, cap_r2_};
    for (int i = 0; i < 2; ++i) {
      if (radii2[i] <= 0.0) continue;
      double k = (heights[i] - p.y) / d.y;
      double u = p.x + k * d.x, v = p.z + k * d.z;
      if (u * u + v * v <= radii2[i]) push(k, i + 1, 0);
    }
  }
  const double px2 = p.x * p.x + p.z * p.z, m = p.x * d.x + p.z * d.z;
  const double pad = 1e-6 * std::max({r2_, h2_ - h1_, std::abs(h1_), std::abs(h2_)});
  for (size_t j = 0; j < segments_.size(); ++j) {
    const Segment& s = segments_[j];
    if (!meets_segment_ring(p, d, Vec2(s.r0, s.y0), Vec2(s.r1, s.y1), pad)) continue;
    // r^2(p.y + k d.y) - |p_xz + k d_xz|^2 = 0, a cubic in k.
    double c[4];
    c[3] = s.a * d.y * d.y * d.y;
    c[2] = d.y * d.y * (3.0 * s.a * p.y + s.b) - a;
    c[1] = d.y * (p.y * (3.0 * s.a * p.y + 2.0 * s.b) + s.c) - 2.0 * m;
    c[0] = ((s.a * p.y + s.b) * p.y + s.c) * p.y + s.d - px2;
    double lo = -kInfinity, hi = kInfinity;
    if (std::abs(d.y) > kEpsilon) {
      lo = (s.y0 - p.y) / d.y;
      hi = (s.y1 - p.y) / d.y;
      if (lo > hi) std::swap(lo, hi);
      double pad = 1e-9 * (std::abs(lo) + std::abs(hi)) + 1e-12;
      lo -= pad;
      hi += pad;
    } else if (p.y < s.y0 || p.y > s.y1) {
      continue;
    }
    double roots[3];
    int n = solve_polynomial(c, 3, lo, hi, roots);
    for (int i = 0; i < n; ++i) {
      double y = p.y + roots[i] * d.y;
      if (y >= s.y0 && y <= s.y1) push(roots[i], 0, j);
    }
  }
  sort_from(out, first);
}

bool Sor::inside(const Vec3& p) const {
  if (p.y < h1_ || p.y > h2_) return false;
  double r2 = p.x * p.x + p.z * p.z;
  if (r2 > r2_ * r2_) return false;
  for (const Segment& s : segments_) {
    if (p.y >= s.y0 && p.y <= s.y1) return r2 <= ((s.a * p.y + s.b) * p.y + s.c) * p.y + s.d;
  }
  return false;
}

Vec3 Sor::normal(const Vec3& p, const LocalCrossing& c) const {
  if (c.face == 1) return {0.0, -1.0, 0.0};
  if (c.face == 2) return {0.0, 1.0, 0.0};
  size_t j = size_t(c.v);
  if (j >= segments_.size()) return {0.0, 1.0, 0.0};
  const Segment& s = segments_[j];
  double k = 0.5 * (p.y * (3.0 * s.a * p.y + 2.0 * s.b) + s.c);
  Vec3 n(p.x, -k, p.z);
  double l = glm::length(n);
  return l > 0.0 ? n / l : Vec3(0.0, 1.0, 0.0);
}

Bounds Sor::bounds() const {
  return {Vec3(-r2_, h1_, -r2_), Vec3(r2_, h2_, r2_)};
}

void check(const LatheDesc&) {}

std::unique_ptr<Shape> make_shape(const LatheDesc& d) { return std::make_unique<Lathe>(d.spline, d.points); }

bool tessellate(const LatheDesc& l, const TessellateOptions& o, TriMesh& m, std::string& /*note*/) {
  int detail = o.detail, segs = circle_segments(o.detail);
  int steps = l.spline == SplineKind::Linear ? 1 : 8 * detail;
  TriMesh part;
  for (const auto& run : sample_runs(lathe_segments(l.spline, l.points), steps)) {
    Profile prof;
    for (const Vec2& q : run) prof.push_back(Vec2(std::abs(q.x), q.y));
    if (l.spline == SplineKind::Linear) {  // sharp corners: one band per segment
      for (size_t k = 0; k + 1 < prof.size(); ++k) revolve(part, {prof[k], prof[k + 1]}, segs);
    } else {
      revolve(part, prof, segs);
    }
  }
  orient_outward(part);
  m.append(std::move(part));
  return true;
}

int crossing_bound(const LatheDesc&) { return kUnknownCrossings; }

void check(const SorDesc& d) { require_sor_points(d.points.size()); }

std::unique_ptr<Shape> make_shape(const SorDesc& d) { return std::make_unique<Sor>(d.points, d.open); }

bool tessellate(const SorDesc& s, const TessellateOptions& o, TriMesh& m, std::string& /*note*/) {
  check(s);
  int detail = o.detail, segs = circle_segments(o.detail);
  const auto& p = s.points;
  Profile prof;
  int steps = 8 * detail;
  for (size_t i = 0; i + 3 < p.size(); ++i) {
    // r^2 as the cubic Hermite through (y1, r1^2), (y2, r2^2) with POV-Ray's slopes.
    double y1 = p[i + 1].y, y2 = p[i + 2].y, h = y2 - y1;
    if (std::abs(p[i + 2].y - p[i].y) < kEpsilon || std::abs(p[i + 3].y - p[i + 1].y) < kEpsilon || !(h > 0.0))
      throw Error("incorrect point in surface of revolution (heights must increase)");
    double k0 = p[i + 1].x * p[i + 1].x, k1 = p[i + 2].x * p[i + 2].x;
    double s0 = 2.0 * p[i + 1].x * (p[i + 2].x - p[i].x) / (p[i + 2].y - p[i].y);
    double s1 = 2.0 * p[i + 2].x * (p[i + 3].x - p[i + 1].x) / (p[i + 3].y - p[i + 1].y);
    for (int k = (i == 0 ? 0 : 1); k <= steps; ++k) {
      double t = double(k) / double(steps), t2 = t * t, t3 = t2 * t;
      double r2 = (2 * t3 - 3 * t2 + 1) * k0 + (t3 - 2 * t2 + t) * h * s0 + (-2 * t3 + 3 * t2) * k1 +
                  (t3 - t2) * h * s1;
      prof.push_back(Vec2(std::sqrt(std::max(0.0, r2)), y1 + t * h));
    }
  }
  TriMesh part;
  revolve(part, prof, segs);
  if (!s.open) {
    if (prof.front().x > 0.0) revolve(part, {{0.0, prof.front().y}, prof.front()}, segs);
    if (prof.back().x > 0.0) revolve(part, {prof.back(), {0.0, prof.back().y}}, segs);
  }
  m.append(std::move(part));
  return true;
}

int crossing_bound(const SorDesc&) { return kUnknownCrossings; }

}  // namespace lucent
