// POV-Ray `triangle { p0, p1, p2 }`: a flat triangle, hit from both sides,
// intersected in double precision with a watertight test (inclusive edges,
// so a ray through a shared edge hits both neighbours, never neither).
// SmoothTriangle (smooth_triangle.h) derives from it.
#pragma once

#include "core/geometry/shape.h"

namespace lucent {

class Triangle : public Shape {
 public:
  // Collinear or coincident vertices (or a non-finite one) make the triangle
  // degenerate: it is never hit, as in POV-Ray.
  Triangle(const Vec3& p0, const Vec3& p1, const Vec3& p2);

  // At most one crossing. face is 0; u and v are the barycentric weights of
  // p1 and p2 at the hit (p0's weight is 1 - u - v). A ray in the triangle's
  // plane never hits.
  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  // POV-Ray 3.7's Inside_Triangle: a triangle has no inside, always false.
  bool inside(const Vec3& p) const override;
  // The face normal, constant, with POV-Ray's orientation:
  // normalize((p0 - p1) x (p2 - p1)).
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  // The box around the three vertices (empty when degenerate).
  Bounds bounds() const override;

  bool degenerate() const { return degenerate_; }
  const Vec3& vertex(int i) const { return p_[i]; }
  const Vec3& face_normal() const { return face_normal_; }

 protected:
  // The ray-triangle test shared with SmoothTriangle: true and `c` filled
  // when the ray hits with tmin < t < tmax.
  bool hit(const Ray& ray, double tmin, double tmax, LocalCrossing& c) const;

  Vec3 p_[3];
  Vec3 face_normal_{0.0, 1.0, 0.0};
  bool degenerate_ = false;
};

// The triangle module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const TriangleDesc& d);
std::unique_ptr<Shape> make_shape(const TriangleDesc& d);
bool tessellate(const TriangleDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const TriangleDesc& d);

}  // namespace lucent
