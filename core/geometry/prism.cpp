// Prism: caps, the cubic of each spline segment against the ray (linear and
// conic sweeps), the inside test and the normal; see prism.h.
#include "core/geometry/prism.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/math/polynomial.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"
#include <algorithm>
#include "core/mesh/outline2d.h"

namespace lucent {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

}  // namespace

Prism::Prism(SplineKind kind, bool conic, double height1, double height2,
             const std::vector<Vec2>& outline, bool open)
    : segments_(prism_segments(kind, outline)),
      h1_(std::min(height1, height2)),
      h2_(std::max(height1, height2)),
      conic_(conic),
      open_(open) {
  lo_ = Vec2(kInfinity);
  hi_ = Vec2(-kInfinity);
  for (const CubicSegment2& g : segments_) {
    lo_ = glm::min(lo_, g.lo);
    hi_ = glm::max(hi_, g.hi);
  }
}

bool Prism::in_outline(double u, double v) const {
  if (u < lo_.x || u > hi_.x || v < lo_.y || v > hi_.y) return false;
  return count_crossings(segments_, Vec2(u, v)) & 1;
}

void Prism::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  double len = glm::length(ray.direction);
  if (!(len > 0.0) || !std::isfinite(len)) return;
  const Vec3 p = ray.origin;
  const Vec3 d = ray.direction / len;
  const size_t first = out.size();
  auto push = [&](double k, int face, double s, int segment) {
    double t = k / len;
    if (t > tmin && t < tmax) out.push_back({t, face, s, double(segment)});
  };

  // Caps.
  if (std::abs(d.y) < kEpsilon) {
    if (p.y < h1_ || p.y > h2_) return;
  } else if (!open_) {
    const double heights[2] = {h1_, h2_};
    for (int i = 0; i < 2; ++i) {
      double h = heights[i];
      if (conic_ && std::abs(h) <= kEpsilon) continue;
      double k = (h - p.y) / d.y;
      double u = p.x + k * d.x, v = p.z + k * d.z;
      if (conic_) {
        u /= h;
        v /= h;
      }
      if (in_outline(u, v)) push(k, i + 1, 0.0, 0);
    }
  }

  // Sides: a cubic in the spline parameter per segment.
  if (std::abs(d.x) <= kEpsilon && std::abs(d.z) <= kEpsilon) {
    if (out.size() == first + 2 && out[first].t > out[first + 1].t)
      std::swap(out[first], out[first + 1]);
    return;
  }
  // Conic sweep: (x/y, z/y) on the curve eliminates the ray parameter as
  // X(s) k1 + Z(s) k2 + k3 = 0.
  const double k1 = p.z * d.y - p.y * d.z, k2 = p.y * d.x - p.x * d.y, k3 = p.x * d.z - p.z * d.x;
  for (size_t j = 0; j < segments_.size(); ++j) {
    const CubicSegment2& g = segments_[j];
    double c[4];
    if (!conic_) {
      // Linear sweep: the ray's x-z line through the curve point.
      c[3] = g.a.x * d.z - g.a.y * d.x;
      c[2] = g.b.x * d.z - g.b.y * d.x;
      c[1] = g.c.x * d.z - g.c.y * d.x;
      c[0] = d.z * (g.d.x - p.x) - d.x * (g.d.y - p.z);
    } else {
      c[3] = g.a.x * k1 + g.a.y * k2;
      c[2] = g.b.x * k1 + g.b.y * k2;
      c[1] = g.c.x * k1 + g.c.y * k2;
      c[0] = g.d.x * k1 + g.d.y * k2 + k3;
    }
    double roots[3];
    int n = solve_polynomial(c, 3, 0.0, 1.0, roots);
    for (int i = 0; i < n; ++i) {
      double s = roots[i];
      Vec2 q = g.at(s);
      double k;
      if (!conic_) {
        k = std::abs(d.x) >= std::abs(d.z) ? (q.x - p.x) / d.x : (q.y - p.z) / d.z;
      } else {
        // p + k d = y (X, 1, Z): solve through the better-conditioned of x and z.
        double hx = d.x - q.x * d.y, hz = d.z - q.y * d.y;
        if (std::abs(hx) >= std::abs(hz)) {
          if (std::abs(hx) <= kEpsilon) continue;
          k = (q.x * p.y - p.x) / hx;
        } else {
          if (std::abs(hz) <= kEpsilon) continue;
          k = (q.y * p.y - p.z) / hz;
        }
      }
      double y = p.y + k * d.y;
      if (y >= h1_ && y <= h2_) push(k, 0, s, int(j));
    }
  }
  std::sort(out.begin() + std::ptrdiff_t(first), out.end(),
            [](const LocalCrossing& a, const LocalCrossing& b) { return a.t < b.t; });
}

bool Prism::inside(const Vec3& p) const {
  if (!(p.y >= h1_ && p.y < h2_)) return false;
  double u = p.x, v = p.z;
  if (conic_) {
    if (std::abs(p.y) <= kEpsilon) return false;
    u /= p.y;
    v /= p.y;
  }
  return in_outline(u, v);
}

Vec3 Prism::normal(const Vec3& p, const LocalCrossing& c) const {
  if (c.face != 0) return {0.0, 1.0, 0.0};
  size_t j = size_t(c.v);
  if (j >= segments_.size()) return {0.0, 1.0, 0.0};
  Vec2 tan = segments_[j].tangent(c.u);
  Vec3 n(tan.y, 0.0, -tan.x);
  if (conic_) {
    if (std::abs(p.y) <= kEpsilon) return {0.0, 1.0, 0.0};
    n.y = -(p.x * n.x + p.z * n.z) / p.y;
  }
  double l = glm::length(n);
  return l > 0.0 ? n / l : Vec3(0.0, 1.0, 0.0);
}

Bounds Prism::bounds() const {
  if (!conic_) return {Vec3(lo_.x, h1_, lo_.y), Vec3(hi_.x, h2_, hi_.y)};
  double xs[4] = {lo_.x * h1_, lo_.x * h2_, hi_.x * h1_, hi_.x * h2_};
  double zs[4] = {lo_.y * h1_, lo_.y * h2_, hi_.y * h1_, hi_.y * h2_};
  return {Vec3(*std::min_element(xs, xs + 4), h1_, *std::min_element(zs, zs + 4)),
          Vec3(*std::max_element(xs, xs + 4), h2_, *std::max_element(zs, zs + 4))};
}

void check(const PrismDesc&) {}

std::unique_ptr<Shape> make_shape(const PrismDesc& d) {
  return std::make_unique<Prism>(d.spline, d.conic, d.height1, d.height2, d.points, d.open);
}

bool tessellate(const PrismDesc& p, const TessellateOptions& o, TriMesh& m, std::string& /*note*/) {
  int detail = o.detail;
  int steps = p.spline == SplineKind::Linear ? 1 : 8 * detail;
  auto loops = sample_runs(prism_segments(p.spline, p.points), steps);
  for (auto& l : loops)
    if (l.size() > 1 && glm::length(l.back() - l.front()) <= 1e-9 * (1.0 + glm::length(l.front()))) l.pop_back();
  std::erase_if(loops, [](const std::vector<Vec2>& l) { return l.size() < 3; });
  double ylo = std::min(p.height1, p.height2), yhi = std::max(p.height1, p.height2);
  auto at = [&](const Vec2& q, double y) {
    return p.conic ? Vec3(q.x * y, y, q.y * y) : Vec3(q.x, y, q.y);
  };
  TriMesh part;
  // Even-odd: loops inside an odd number of others are holes.
  std::vector<int> depth = orient_by_nesting(loops);
  for (size_t li = 0; li < loops.size(); ++li) {
    const auto& l = loops[li];
    bool hole = depth[li] % 2 == 1;
    size_t n = l.size();
    size_t first_v = part.positions.size(), first_i = part.indices.size();
    if (p.spline != SplineKind::Linear) {  // smooth sides: one shared ring, bottom then top
      for (size_t r = 0; r < n; ++r) part.positions.push_back(at(l[r], ylo));
      for (size_t r = 0; r < n; ++r) part.positions.push_back(at(l[r], yhi));
      for (size_t r = 0; r < n; ++r) {
        uint32_t b0 = uint32_t(first_v + r), b1 = uint32_t(first_v + (r + 1) % n);
        uint32_t t0 = b0 + uint32_t(n), t1 = b1 + uint32_t(n);
        add_triangle(part, b0, t1, b1);
        add_triangle(part, b0, t0, t1);
      }
      compute_normals(part, first_v, first_i);
    } else {  // flat sides: one quad of its own per edge
      for (size_t k = 0; k < n; ++k) {
        const Vec2& q0 = l[k];
        const Vec2& q1 = l[(k + 1) % n];
        uint32_t b = uint32_t(part.positions.size());
        part.positions.insert(part.positions.end(), {at(q0, ylo), at(q1, ylo), at(q1, yhi), at(q0, yhi)});
        size_t first = part.indices.size();
        add_triangle(part, b, b + 2, b + 1);
        add_triangle(part, b, b + 3, b + 2);
        compute_normals(part, b, first);
      }
    }
    if (p.open || hole) continue;
    std::vector<std::vector<Vec2>> inner;  // the holes directly inside this loop
    for (size_t o = 0; o < loops.size(); ++o)
      if (depth[o] == depth[li] + 1 && in_loop(l, loops[o].front())) inner.push_back(loops[o]);
    std::vector<Vec3> bottom, top;
    for (const Vec2& q : bridge_holes(l, inner)) {
      bottom.push_back(at(q, ylo));
      top.push_back(at(q, yhi));
    }
    add_flat(part, bottom, Vec3(0.0, -1.0, 0.0));
    add_flat(part, top, Vec3(0.0, 1.0, 0.0));
  }
  if (!p.open && signed_volume(part) < 0.0) part.flip();
  m.append(std::move(part));
  return true;
}

int crossing_bound(const PrismDesc&) { return kUnknownCrossings; }

}  // namespace lucent
