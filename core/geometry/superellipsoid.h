// POV-Ray `superellipsoid { <e, n> }`: the solid
//   (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) <= 1
// inside the box [-1, 1]^3. As in POV-Ray 3.7 (super.cpp) the ray is cut at
// the planes x = 0, y = 0, z = 0, x = +-y, x = +-z and y = +-z, on which
// pieces the surface function is well behaved; each piece is sampled for sign
// changes, and each change is refined to full double precision.
#pragma once

#include "core/geometry/shape.h"

namespace lucent {

class Superellipsoid : public Shape {
 public:
  // e and n must be positive (POV-Ray divides by them).
  Superellipsoid(double e, double n);

  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  // POV-Ray: the surface function below 1e-10.
  bool inside(const Vec3& p) const override;
  // The gradient of the surface function, written as POV-Ray does to avoid
  // powers of zero.
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;
  bool inside_within_bounds() const override { return true; }

  // The surface function minus one: negative inside, zero on the surface.
  double evaluate(const Vec3& p) const;

 private:
  double ex_;  // 2 / e
  double ez_;  // 2 / n
};

// The superellipsoid module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const SuperellipsoidDesc& d);
std::unique_ptr<Shape> make_shape(const SuperellipsoidDesc& d);
bool tessellate(const SuperellipsoidDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const SuperellipsoidDesc& d);

}  // namespace lucent
