// Box: POV-Ray's `box { corner1, corner2 }`, an axis-aligned solid box in its
// local space (rotations come from the object's transform).
#pragma once

#include "core/geometry/shape.h"

namespace lucent {

// An axis-aligned box. Face ids name the face a crossing lies on:
//   0: x = lo.x (normal -x)   1: x = hi.x (normal +x)
//   2: y = lo.y (normal -y)   3: y = hi.y (normal +y)
//   4: z = lo.z (normal -z)   5: z = hi.z (normal +z)
// that is, face = 2 * axis + (1 on the high side).
// inside(): the closed box, lo <= p <= hi on every axis (POV-Ray's Inside_Box
// counts the faces as inside).
// uv(): POV-Ray's box uv_mapping, a cube unfolded into a cross: the point is
// first scaled to [0, 1]^3, then each face takes a quarter of u and a third of
// v: -x at u in [0, 1/4], +z at [1/4, 1/2], +x at [1/2, 3/4], -z at [3/4, 1]
// (all with v in [1/3, 2/3]), -y below and +y above +z. No face is mirrored
// when seen from outside.
// A ray that only touches an edge or corner (enters and leaves at the same t)
// gives one crossing there. A zero-thickness box is accepted and behaves as a
// flat rectangle crossed once.
class Box final : public Shape {
 public:
  // The corners may be given in any order. Throws Error for non-finite corners.
  Box(const Vec3& corner1, const Vec3& corner2);

  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  bool inside(const Vec3& p) const override;
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override { return {lo_, hi_}; }
  bool inside_within_bounds() const override { return true; }
  Vec2 uv(const Vec3& p, const LocalCrossing& c) const override;

  const Vec3& lo() const { return lo_; }
  const Vec3& hi() const { return hi_; }

 private:
  Vec3 lo_;
  Vec3 hi_;
};

// The box module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const BoxDesc& d);
std::unique_ptr<Shape> make_shape(const BoxDesc& d);
bool tessellate(const BoxDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const BoxDesc& d);

}  // namespace lucent
