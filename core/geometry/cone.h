// Cone: POV-Ray's `cone { base, base_radius, cap, cap_radius [open] }`, a
// truncated circular cone (frustum) between two end points, with or without
// its end caps.
#pragma once

#include "core/geometry/shape.h"

namespace lucent {

// A cone whose radius goes linearly from base_radius at `base` to cap_radius
// at `cap`. Either radius may be zero (a pointed cone); equal radii give a
// cylinder. Unlike POV-Ray, the ends are never swapped internally, so the face
// ids always refer to the points as given.
// Face ids: 0 = the slanted side, 1 = the cap disc at `base` (normal away from
// cap), 2 = the cap disc at `cap` (normal away from base). An open cone, or an
// end whose radius is zero, has no cap disc there.
// inside(): the solid frustum, capped or open alike, as POV-Ray's Inside_Cone:
// POV-Ray only moves the boundary by 1e-10 (of the larger radius squared
// across, of the length along the axis), inwards for a capped cone and
// outwards for an open one.
// uv(): (0, 0); POV-Ray defines no uv_mapping for cones.
// A ray through the rim of a capped end gives the cap crossing only.
class Cone final : public Shape {
 public:
  // Throws Error when base and cap coincide, or a radius is negative or not
  // finite. Both radii zero gives a cone that is never hit.
  Cone(const Vec3& base, double base_radius, const Vec3& cap, double cap_radius, bool open);

  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  bool inside(const Vec3& p) const override;
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;
  bool inside_within_bounds() const override { return true; }

  const Vec3& base() const { return base_; }
  const Vec3& cap() const { return cap_; }
  double base_radius() const { return base_radius_; }
  double cap_radius() const { return cap_radius_; }
  bool open() const { return open_; }

 private:
  // The radius at axial distance z from base.
  double radius_at(double z) const { return base_radius_ + slope_ * z; }
  bool has_base_cap() const { return !open_ && base_radius_ > 0.0; }
  bool has_top_cap() const { return !open_ && cap_radius_ > 0.0; }

  Vec3 base_;
  Vec3 cap_;
  Vec3 axis_;  // unit vector from base to cap
  double length_;
  double base_radius_;
  double cap_radius_;
  double slope_;  // (cap_radius - base_radius) / length
  bool open_;
};

// The cone module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const ConeDesc& d);
std::unique_ptr<Shape> make_shape(const ConeDesc& d);
bool tessellate(const ConeDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const ConeDesc& d);

}  // namespace lucent
