// Polygon: plane intersection and the even-odd point-in-polygon test over its
// closed sub-polygons; see polygon.h.
#include "core/geometry/polygon.h"

#include <cmath>
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"
#include <algorithm>
#include "core/base/error.h"
#include "core/mesh/mesh_clip.h"
#include "core/mesh/outline2d.h"

namespace lucent {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON and ZERO_TOLERANCE

double length2(const Vec3& v) {
  return glm::dot(v, v);
}

}  // namespace

Polygon::Polygon(const std::vector<Vec3>& points) {
  size_t n = points.size();
  if (n < 3) {
    degenerate_ = true;
    return;
  }
  // The frame: u towards the first point away from p0, w normal to u and the
  // first point off that line, v = w x u (POV-Ray's choice of frame).
  origin_ = points[0];
  size_t i = 1;
  Vec3 u(0.0), v(0.0), w(0.0);
  for (; i < n; ++i) {
    u = points[i] - origin_;
    if (length2(u) > kEpsilon) break;
  }
  if (i == n) degenerate_ = true;
  for (++i; i < n; ++i) {
    v = points[i] - origin_;
    w = glm::cross(u, v);
    if (length2(v) > kEpsilon && length2(w) > kEpsilon) break;
  }
  if (i >= n) degenerate_ = true;
  if (degenerate_) return;
  u = glm::cross(v, w);
  v = glm::cross(w, u);
  u_ = glm::normalize(u);
  v_ = glm::normalize(v);
  w_ = glm::normalize(w);
  points_.reserve(n);
  for (const Vec3& p : points) {
    Vec3 d = p - origin_;
    if (std::abs(glm::dot(d, w_)) > kEpsilon) degenerate_ = true;  // not coplanar
    points_.push_back({glm::dot(d, u_), glm::dot(d, v_)});
    bounds_.extend(p);
  }
  if (degenerate_) bounds_ = Bounds{};
}

void Polygon::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  if (degenerate_) return;
  double dn = glm::dot(ray.direction, w_);
  double len = glm::length(ray.direction);
  if (!(std::abs(dn) >= kEpsilon * len)) return;  // parallel to the plane
  double t = glm::dot(origin_ - ray.origin, w_) / dn;
  if (!(t > tmin && t < tmax)) return;
  Vec3 d = ray.at(t) - origin_;
  if (contains_2d(glm::dot(d, u_), glm::dot(d, v_))) out.push_back({t, 0, 0.0, 0.0});
}

bool Polygon::contains_2d(double tx, double ty) const {
  // Crossings of the +x ray from (tx, ty) with every edge; after an edge that
  // returns to the current sub-polygon's first point the next point starts a
  // new sub-polygon (no edge joins them).
  size_t n = points_.size();
  const Vec2* v0 = &points_[0];
  const Vec2* v1 = &points_[1];
  const Vec2* first = v0;
  bool y0 = v0->y >= ty;
  bool inside = false;
  for (size_t i = 1; i < n;) {
    bool y1 = v1->y >= ty;
    if (y0 != y1) {
      // The edge straddles the line y = ty: does it cross to the right of tx?
      bool right = (v1->y - ty) * (v0->x - v1->x) >= (v1->x - tx) * (v0->y - v1->y);
      if (right == y1) inside = !inside;
    }
    if (i + 2 < n && v1->x == first->x && v1->y == first->y) {
      v0 = &points_[++i];
      v1 = &points_[++i];
      y0 = v0->y >= ty;
      first = v0;
    } else {
      v0 = v1;
      if (++i < n) v1 = &points_[i];
      y0 = y1;
    }
  }
  return inside;
}

bool Polygon::inside(const Vec3& /*p*/) const {
  return false;
}

Vec3 Polygon::normal(const Vec3& /*p*/, const LocalCrossing& /*c*/) const {
  return w_;
}

Bounds Polygon::bounds() const {
  return bounds_;
}

void check(const PolygonDesc& d) {
  for (const Vec3& p : d.points)
    if (!is_finite(p)) throw Error("polygon point is not finite");
}

std::unique_ptr<Shape> make_shape(const PolygonDesc& d) {
  check(d);
  return std::make_unique<Polygon>(d.points);
}

// POV-Ray's polygon: sub-polygons (each closed by a copy of its first point)
// filled by the even-odd rule, so one inside another is a hole; an outline
// that crosses itself (a pentagram) is filled on a grid cut along it.
bool tessellate(const PolygonDesc& p, const TessellateOptions& o, TriMesh& m, std::string& note) {
  check(p);
  int detail = o.detail;
  std::vector<std::vector<Vec3>> subs;
  for (size_t start = 0; start < p.points.size();) {
    size_t end = start + 1;
    while (end < p.points.size() && p.points[end] != p.points[start]) ++end;
    std::vector<Vec3> sub(p.points.begin() + long(start), p.points.begin() + long(std::min(end, p.points.size())));
    if (sub.size() >= 3) subs.push_back(std::move(sub));
    start = end + 1;
  }
  if (subs.empty()) throw Error("polygon needs at least three points");
  Vec3 n(0.0);  // Newell's normal of the first sub-polygon
  const auto& s0 = subs.front();
  for (size_t i = 0; i < s0.size(); ++i) {
    const Vec3& a = s0[i];
    const Vec3& b = s0[(i + 1) % s0.size()];
    n += Vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  if (!(glm::length(n) > 0.0)) throw Error("polygon points are collinear");
  n = glm::normalize(n);
  // In the plane's 2D frame: depths, windings, then each outer loop with its holes.
  Vec3 helper = std::abs(n.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
  Vec3 u = glm::normalize(glm::cross(helper, n)), v = glm::cross(n, u);
  double d = glm::dot(s0.front(), n);
  std::vector<std::vector<Vec2>> loops;
  bool crossing = false;
  for (const auto& sub : subs) {
    loops.emplace_back();
    for (const Vec3& q : sub) loops.back().push_back(Vec2(glm::dot(q, u), glm::dot(q, v)));
    crossing = crossing || self_intersects(loops.back());
  }
  if (crossing) {
    Vec2 lo(kInfinity), hi(-kInfinity);
    for (const auto& l : loops)
      for (const Vec2& q : l) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
      }
    int cells = std::min(1024, 64 * detail);
    TriMesh part;
    add_grid_face(part, u * lo.x + v * lo.y + n * d, u * (hi.x - lo.x), v * (hi.y - lo.y), cells);
    clip_mesh(part, [&](const Vec3& q) {
      Vec2 p2(glm::dot(q, u), glm::dot(q, v));
      bool in = false;
      for (const auto& l : loops) in = in != in_loop(l, p2);
      return in;
    });
    m.append(std::move(part));
    note = "polygon: its self-crossing outline filled on a " + std::to_string(cells) + " x " +
           std::to_string(cells) + " grid (corners rounded)";
    return true;
  }
  if (subs.size() == 1) return add_flat(m, subs.front(), n), true;
  std::vector<int> depth = orient_by_nesting(loops);
  for (size_t a = 0; a < loops.size(); ++a) {
    if (depth[a] % 2 == 1) continue;
    std::vector<std::vector<Vec2>> inner;
    for (size_t b = 0; b < loops.size(); ++b)
      if (depth[b] == depth[a] + 1 && in_loop(loops[a], loops[b].front())) inner.push_back(loops[b]);
    std::vector<Vec3> pts;
    for (const Vec2& q : bridge_holes(loops[a], inner)) pts.push_back(u * q.x + v * q.y + n * d);
    add_flat(m, pts, n);
  }
  return true;
}

int crossing_bound(const PolygonDesc&) { return 1; }

}  // namespace lucent
