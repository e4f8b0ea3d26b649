// Box intersection (slab method), inside test, normal and cube uv. See box.h
// for the face ids and conventions.
#include "core/geometry/box.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/base/error.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"

namespace lucent {

Box::Box(const Vec3& corner1, const Vec3& corner2)
    : lo_(glm::min(corner1, corner2)), hi_(glm::max(corner1, corner2)) {
  if (!is_finite(corner1) || !is_finite(corner2)) throw Error("box corners must be finite");
}

void Box::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  // Intersect the three slabs: the ray is inside the box between the last
  // entering and the first leaving slab plane.
  double t_enter = -kInfinity, t_leave = kInfinity;
  int face_enter = -1, face_leave = -1;
  for (int axis = 0; axis < 3; ++axis) {
    double o = ray.origin[axis], d = ray.direction[axis];
    if (d == 0.0) {
      // Parallel to this slab: either always between its planes or never.
      if (o < lo_[axis] || o > hi_[axis]) return;
      continue;
    }
    double t_lo = (lo_[axis] - o) / d;
    double t_hi = (hi_[axis] - o) / d;
    int f_lo = 2 * axis, f_hi = 2 * axis + 1;
    if (t_lo > t_hi) {
      std::swap(t_lo, t_hi);
      std::swap(f_lo, f_hi);
    }
    if (t_lo > t_enter) {
      t_enter = t_lo;
      face_enter = f_lo;
    }
    if (t_hi < t_leave) {
      t_leave = t_hi;
      face_leave = f_hi;
    }
  }
  if (face_enter < 0 || t_enter > t_leave) return;  // a zero direction, or a miss
  if (t_enter > tmin && t_enter < tmax) out.push_back({t_enter, face_enter, 0.0, 0.0});
  // Touching an edge or a corner, or crossing a flat box: one crossing only.
  if (t_leave == t_enter) return;
  if (t_leave > tmin && t_leave < tmax) out.push_back({t_leave, face_leave, 0.0, 0.0});
}

bool Box::inside(const Vec3& p) const {
  return p.x >= lo_.x && p.x <= hi_.x && p.y >= lo_.y && p.y <= hi_.y && p.z >= lo_.z &&
         p.z <= hi_.z;
}

Vec3 Box::normal(const Vec3& /*p*/, const LocalCrossing& c) const {
  Vec3 n(0.0);
  int axis = std::clamp(c.face, 0, 5) / 2;
  n[axis] = (c.face & 1) ? 1.0 : -1.0;
  return n;
}

Vec2 Box::uv(const Vec3& p, const LocalCrossing& c) const {
  // The point scaled into the unit cube (a flat axis maps to 0).
  Vec3 s(0.0);
  for (int axis = 0; axis < 3; ++axis) {
    double extent = hi_[axis] - lo_[axis];
    if (extent > 0.0) s[axis] = (p[axis] - lo_[axis]) / extent;
  }
  constexpr double kThird = 1.0 / 3.0;
  switch (c.face) {
    case 0:  // -x: left of the row
      return {s.z * 0.25, kThird + s.y * kThird};
    case 1:  // +x: third in the row
      return {0.75 - s.z * 0.25, kThird + s.y * kThird};
    case 2:  // -y: below +z
      return {0.25 + s.x * 0.25, s.z * kThird};
    case 3:  // +y: above +z
      return {0.25 + s.x * 0.25, 1.0 - s.z * kThird};
    case 4:  // -z: right of the row
      return {1.0 - s.x * 0.25, kThird + s.y * kThird};
    case 5:  // +z: second in the row
      return {0.25 + s.x * 0.25, kThird + s.y * kThird};
    default:
      return {0.0, 0.0};
  }
}

void check(const BoxDesc&) {}

std::unique_ptr<Shape> make_shape(const BoxDesc& d) { return std::make_unique<Box>(d.corner1, d.corner2); }

bool tessellate(const BoxDesc& b, const TessellateOptions& o, TriMesh& m, std::string& /*note*/) {
  int n = o.fine ? 16 * std::max(1, o.detail) : 1;  // splits of each face
  Vec3 lo = glm::min(b.corner1, b.corner2), hi = glm::max(b.corner1, b.corner2);
  Vec3 size = hi - lo;
  for (int axis = 0; axis < 3; ++axis) {
    int u = (axis + 1) % 3, v = (axis + 2) % 3;  // e_u x e_v = e_axis
    Vec3 du(0.0), dv(0.0), off(0.0);
    du[u] = size[u];
    dv[v] = size[v];
    off[axis] = size[axis];
    add_grid_face(m, lo + off, du, dv, n);  // facing +axis
    add_grid_face(m, lo, dv, du, n);        // facing -axis
  }
  return true;
}

int crossing_bound(const BoxDesc&) { return 2; }

}  // namespace lucent
