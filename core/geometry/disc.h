// Disc: POV-Ray's `disc { center, normal, radius [, hole_radius] }`, a flat
// disc, or a ring when it has a hole, with no thickness.
#pragma once

#include "core/geometry/shape.h"

namespace lucent {

// A disc in the plane through `center` perpendicular to `normal`, covering the
// points whose distance r from the centre has hole_radius <= r <= radius (both
// ends included, as in POV-Ray).
// Face ids: 0 is the only face. normal(): the unit normal as given, on both
// sides of the disc.
// inside(): POV-Ray's Inside_Disc: the whole open half-space behind the normal,
// n.(p - center) < 0, regardless of the radius (a disc has no interior).
// bounds(): the tight box of the outer rim. uv(): (0, 0); POV-Ray defines no
// uv_mapping for discs.
class Disc final : public Shape {
 public:
  // The normal is normalised here. Throws Error for a zero or non-finite
  // normal, or a negative or non-finite radius. A hole at least as large as
  // the radius leaves at most the rim circle.
  Disc(const Vec3& center, const Vec3& normal, double radius, double hole_radius = 0.0);

  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  bool inside(const Vec3& p) const override;
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;

  const Vec3& center() const { return center_; }
  const Vec3& unit_normal() const { return normal_; }
  double radius() const { return radius_; }
  double hole_radius() const { return hole_radius_; }

 private:
  Vec3 center_;
  Vec3 normal_;  // unit length
  double radius_;
  double hole_radius_;
};

// The disc module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const DiscDesc& d);
std::unique_ptr<Shape> make_shape(const DiscDesc& d);
bool tessellate(const DiscDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const DiscDesc& d);

}  // namespace lucent
