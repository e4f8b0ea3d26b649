// Spline segments for prism and lathe, and the crossing count; see spline2d.h.
#include "core/geometry/spline2d.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/math/polynomial.h"

namespace lucent {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

bool same_point(const Vec2& p, const Vec2& q) {
  return std::abs(p.x - q.x) < kEpsilon && std::abs(p.y - q.y) < kEpsilon;
}

// Grows [lo, hi] of one coordinate to the extrema of the cubic inside (0, 1).
void extend_to_extrema(double a, double b, double c, double d, double& lo, double& hi) {
  double deriv[3] = {c, 2.0 * b, 3.0 * a};
  double roots[2];
  int n = solve_polynomial(deriv, 2, 0.0, 1.0, roots);
  for (int i = 0; i < n; ++i) {
    double s = roots[i];
    double v = ((a * s + b) * s + c) * s + d;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

}  // namespace

CubicSegment2 make_segment(SplineKind kind, const Vec2* p, bool bezier_reversed) {
  CubicSegment2 g;
  switch (kind) {
    case SplineKind::Linear:
      g.c = p[1] - p[0];
      g.d = p[0];
      break;
    case SplineKind::Quadratic:  // from p[1] to p[2]; p[0] sets the start tangent
      g.b = 0.5 * p[0] - p[1] + 0.5 * p[2];
      g.c = 0.5 * (p[2] - p[0]);
      g.d = p[1];
      break;
    case SplineKind::Cubic:  // Catmull-Rom from p[1] to p[2]
      g.a = -0.5 * p[0] + 1.5 * p[1] - 1.5 * p[2] + 0.5 * p[3];
      g.b = p[0] - 2.5 * p[1] + 2.0 * p[2] - 0.5 * p[3];
      g.c = 0.5 * (p[2] - p[0]);
      g.d = p[1];
      break;
    case SplineKind::Bezier: {
      Vec2 q0 = bezier_reversed ? p[3] : p[0], q1 = bezier_reversed ? p[2] : p[1];
      Vec2 q2 = bezier_reversed ? p[1] : p[2], q3 = bezier_reversed ? p[0] : p[3];
      g.a = -q0 + 3.0 * q1 - 3.0 * q2 + q3;
      g.b = 3.0 * q0 - 6.0 * q1 + 3.0 * q2;
      g.c = 3.0 * (q1 - q0);
      g.d = q0;
      break;
    }
  }
  Vec2 start = g.at(0.0), end = g.at(1.0);
  g.lo = glm::min(start, end);
  g.hi = glm::max(start, end);
  if (kind == SplineKind::Bezier) {
    // POV-Ray bounds a Bezier piece by its control points.
    for (int i = 0; i < 4; ++i) {
      g.lo = glm::min(g.lo, p[i]);
      g.hi = glm::max(g.hi, p[i]);
    }
  } else {
    extend_to_extrema(g.a.x, g.b.x, g.c.x, g.d.x, g.lo.x, g.hi.x);
    extend_to_extrema(g.a.y, g.b.y, g.c.y, g.d.y, g.lo.y, g.hi.y);
  }
  return g;
}

std::vector<CubicSegment2> prism_segments(SplineKind kind, const std::vector<Vec2>& pts) {
  std::vector<CubicSegment2> out;
  const size_t n = pts.size();
  const size_t span = kind == SplineKind::Linear ? 1 : kind == SplineKind::Quadratic ? 2 : 3;
  if (n < span + 1) throw Error("prism: too few points");
  Vec2 first = kind == SplineKind::Linear || kind == SplineKind::Bezier ? pts[0] : pts[1];
  for (size_t i = 0; i + 1 < n; ++i) {
    if (i + span >= n) throw Error("prism: too few points (is the outline closed?)");
    out.push_back(make_segment(kind, &pts[i], true));
    switch (kind) {
      case SplineKind::Linear:
        if (same_point(pts[i + 1], first)) {
          ++i;
          if (i + 1 < n) first = pts[i + 1];
        }
        break;
      case SplineKind::Quadratic:
        if (same_point(pts[i + 2], first)) {
          i += 2;
          if (i + 2 < n) first = pts[i + 2];
        }
        break;
      case SplineKind::Cubic:
        if (same_point(pts[i + 2], first)) {
          i += 3;
          if (i + 2 < n) first = pts[i + 2];
        }
        break;
      case SplineKind::Bezier:
        i += 3;
        break;
    }
  }
  return out;
}

std::vector<CubicSegment2> lathe_segments(SplineKind kind, const std::vector<Vec2>& pts) {
  std::vector<CubicSegment2> out;
  const size_t n = pts.size();
  if (kind == SplineKind::Bezier) {
    if (n < 4 || n % 4 != 0) throw Error("lathe: Bezier splines need four points per segment");
    for (size_t i = 0; i < n; i += 4) out.push_back(make_segment(kind, &pts[i], false));
    return out;
  }
  const size_t span = kind == SplineKind::Linear ? 1 : kind == SplineKind::Quadratic ? 2 : 3;
  if (n < span + 1) throw Error("lathe: too few points");
  for (size_t i = 0; i + span < n; ++i) out.push_back(make_segment(kind, &pts[i], false));
  return out;
}

int count_crossings(const std::vector<CubicSegment2>& segments, const Vec2& q) {
  int count = 0;
  for (const CubicSegment2& g : segments) {
    if (q.y < g.lo.y || q.y > g.hi.y || q.x > g.hi.x) continue;
    double c[4] = {g.d.y - q.y, g.c.y, g.b.y, g.a.y};
    double roots[3];
    int n = solve_polynomial(c, 3, 0.0, 1.0, roots);
    for (int i = 0; i < n; ++i) {
      double s = roots[i];
      double x = ((g.a.x * s + g.b.x) * s + g.c.x) * s + g.d.x;
      if (x >= q.x) ++count;
    }
  }
  return count;
}

std::vector<std::vector<Vec2>> sample_runs(const std::vector<CubicSegment2>& segs, int steps) {
  std::vector<std::vector<Vec2>> runs;
  for (const CubicSegment2& s : segs) {
    Vec2 start = s.at(0.0);
    if (runs.empty() || glm::length(runs.back().back() - start) > 1e-9 * (1.0 + glm::length(start)))
      runs.push_back({start});
    for (int k = 1; k <= steps; ++k) runs.back().push_back(s.at(double(k) / double(steps)));
  }
  return runs;
}

}  // namespace lucent
