// Polygon: plane intersection and the even-odd point-in-polygon test over its
// closed sub-polygons; see polygon.h.
#include "core/geometry/polygon.h"

#include <cmath>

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

}  // namespace lucent
