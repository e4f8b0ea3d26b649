// POV-Ray `smooth_triangle { p0, n0, p1, n1, p2, n2 }`: the flat triangle's
// intersection with a shading normal interpolated from the three vertex
// normals by the barycentrics the crossing carries in (u, v).
#pragma once

#include "core/geometry/triangle.h"

namespace lucent {

class SmoothTriangle : public Triangle {
 public:
  // The vertex normals are normalised here. As in POV-Ray 3.7, the triangle is
  // degenerate (never hit) when the points are, when a vertex normal is zero,
  // or when the vertex normals do not all lie strictly on the same side of the
  // face (all with positive, or all with negative, dot product with it).
  SmoothTriangle(const Vec3& p0, const Vec3& n0, const Vec3& p1, const Vec3& n1, const Vec3& p2,
                 const Vec3& n2);

  // Crossings are Triangle's (u, v: barycentric weights of p1 and p2).
  // normalize((1 - u - v) n0 + u n1 + v n2), with (u, v) from the crossing;
  // the face normal if that sum vanishes. Not flipped towards the face normal.
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;

  const Vec3& vertex_normal(int i) const { return n_[i]; }

 private:
  Vec3 n_[3];
};

// The smooth_triangle module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const SmoothTriangleDesc& d);
std::unique_ptr<Shape> make_shape(const SmoothTriangleDesc& d);
bool tessellate(const SmoothTriangleDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const SmoothTriangleDesc& d);

}  // namespace lucent
