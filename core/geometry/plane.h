// Plane: POV-Ray's `plane { normal, distance }`, an unbounded half-space whose
// surface is the plane n.p = d.
#pragma once

#include "core/geometry/shape.h"

namespace lucent {

// A plane. Face ids: 0 is the only face.
// normal(): the unit plane normal n everywhere (it points out of the solid).
// inside(): the half-space behind the normal, following POV-Ray's Inside_Plane:
// n.p - d < 1e-10, so points on the surface itself count as inside.
// bounds(): Bounds::infinite(). uv(): (0, 0); POV-Ray defines no uv_mapping
// for planes.
class Plane final : public Shape {
 public:
  // The surface is n.p = distance for the normal as given. A non-unit normal
  // is normalised here and the distance divided by the same length, so the
  // surface stays where the arguments put it. Note that POV-Ray's syntax means
  // something else for a non-unit normal: `plane { <0, 2, 0>, 1 }` is y = 1
  // (distance along the unit normal), so a caller translating POV-Ray input
  // normalises the normal itself first (as PlaneDesc already does).
  // Throws Error for a zero or non-finite normal.
  Plane(const Vec3& normal, double distance);

  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  bool inside(const Vec3& p) const override;
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override { return Bounds::infinite(); }

  const Vec3& unit_normal() const { return normal_; }
  double distance() const { return distance_; }

 private:
  Vec3 normal_;      // unit length
  double distance_;  // along normal_
};

// The plane module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const PlaneDesc& d);
std::unique_ptr<Shape> make_shape(const PlaneDesc& d);
bool tessellate(const PlaneDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const PlaneDesc& d);

}  // namespace lucent
