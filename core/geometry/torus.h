// POV-Ray torus: a circle of radius `minor` swept around the y axis at
// distance `major` from it, in the x-z plane, centred at the origin.
//
// Intersection solves the quartic of the implicit surface
//   (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) = 0
// after clipping the ray to the torus' bounding sphere and slab and moving the
// ray origin to the middle of that piece, with a unit direction: the quartic's
// coefficients are then all of the torus' own scale, whatever the ray's origin
// distance or direction length. Roots are mapped back to the caller's t.
#pragma once

#include "core/geometry/shape.h"

namespace lucent {

class Torus : public Shape {
 public:
  // A torus with major <= 0 or minor <= 0 is degenerate: it is never hit and
  // has no inside.
  Torus(double major, double minor);

  // Up to four crossings in increasing t; a tangent ray gives one at its
  // double root. face is always 0.
  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  // POV-Ray: inside when the distance to the core circle is <= minor (the
  // surface counts as inside).
  bool inside(const Vec3& p) const override;
  // Outward unit normal: from the nearest point of the core circle to p.
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  // [-(R + r), -r, -(R + r)] to [R + r, r, R + r].
  Bounds bounds() const override;
  bool inside_within_bounds() const override { return true; }
  // POV-Ray's torus mapping: u around the y axis, v around the tube, both in [0, 1].
  Vec2 uv(const Vec3& p, const LocalCrossing& c) const override;

  double major() const { return major_; }
  double minor() const { return minor_; }

 private:
  double major_;
  double minor_;
  bool degenerate_;
};

// The torus module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const TorusDesc& d);
std::unique_ptr<Shape> make_shape(const TorusDesc& d);
bool tessellate(const TorusDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const TorusDesc& d);

}  // namespace lucent
