// Cylinder: POV-Ray's `cylinder { base, cap, radius [open] }`, a circular
// cylinder between two end points, with or without its end caps.
#pragma once

#include "core/geometry/shape.h"

namespace lucent {

// A cylinder of the given radius around the segment from `base` to `cap`.
// Face ids: 0 = the curved side, 1 = the base cap (normal towards base, away
// from cap), 2 = the top cap at `cap` (normal away from base). An open
// cylinder has no caps and reports only face 0.
// inside(): the solid cylinder, capped or open alike, as POV-Ray's Inside_Cone
// does for cylinders: POV-Ray only moves the boundary by 1e-10 of the radius
// and of the length, inwards for a capped cylinder and outwards for an open
// one (so an open tube still has a solid interior for CSG).
// uv(): (0, 0); POV-Ray defines no uv_mapping for cylinders.
// A ray through the rim of a capped cylinder gives the cap crossing only, so
// crossings still alternate between entering and leaving.
class Cylinder final : public Shape {
 public:
  // Throws Error when base and cap coincide (POV-Ray's "degenerate cylinder")
  // or the radius is negative or not finite. A zero radius is never hit.
  Cylinder(const Vec3& base, const Vec3& cap, double radius, bool open);

  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  bool inside(const Vec3& p) const override;
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;
  bool inside_within_bounds() const override { return true; }

  const Vec3& base() const { return base_; }
  const Vec3& cap() const { return cap_; }
  double radius() const { return radius_; }
  bool open() const { return open_; }

 private:
  Vec3 base_;
  Vec3 cap_;
  Vec3 axis_;  // unit vector from base to cap
  double length_;
  double radius_;
  bool open_;
};

// The cylinder module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const CylinderDesc& d);
std::unique_ptr<Shape> make_shape(const CylinderDesc& d);
bool tessellate(const CylinderDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const CylinderDesc& d);

}  // namespace lucent
