// Quadric: POV-Ray's `quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }`, the solid
// A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J <= 0.
#pragma once

#include "core/geometry/shape.h"

namespace lucent {

// A general second-degree surface, unbounded (as POV-Ray's, unless clipped).
// intersect_all(): POV-Ray's Quadric::Intersect - a ray that only touches
// the surface (discriminant <= 0) misses it, and one with no quadratic term
// has its single linear root. inside(): the value is <= 0, as Inside_Quadric.
// normal(): the normalised gradient, +x where it vanishes.
class Quadric final : public Shape {
 public:
  // Throws Error for non-finite coefficients or a quadric that is all zero.
  Quadric(const Vec3& square, const Vec3& mixed, const Vec3& linear, double constant);

  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  bool inside(const Vec3& p) const override;
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override { return Bounds::infinite(); }

  double value(const Vec3& p) const;

 private:
  Vec3 square_;  // A, B, C: x^2, y^2, z^2
  Vec3 mixed_;   // D, E, F: xy, xz, yz
  Vec3 linear_;  // G, H, I: x, y, z
  double constant_;
};

// The quadric module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const QuadricDesc& d);
std::unique_ptr<Shape> make_shape(const QuadricDesc& d);
bool tessellate(const QuadricDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const QuadricDesc& d);

}  // namespace lucent
