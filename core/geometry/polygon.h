// POV-Ray `polygon { n, p0, ..., pn-1 }`: flat, coplanar points forming one or
// more closed sub-polygons (each closed by repeating its first point), filled
// by the even-odd rule over all their edges together, hit from both sides.
#pragma once

#include <vector>

#include "core/geometry/shape.h"

namespace lucent {

class Polygon : public Shape {
 public:
  // `points` as POV-Ray's parser leaves them: each sub-polygon closed by an
  // exact copy of its first point. Collinear or non-coplanar points make the
  // polygon degenerate: it is never hit (POV-Ray ignores it).
  explicit Polygon(const std::vector<Vec3>& points);

  // At most one crossing (face 0); a ray in the polygon's plane never hits.
  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  // POV-Ray: a polygon has no inside, always false.
  bool inside(const Vec3& p) const override;
  // The plane's normal, constant: POV-Ray's w = u x v of its first non-degenerate corner.
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;

  bool degenerate() const { return degenerate_; }
  // The even-odd test in the polygon's own 2D frame (POV-Ray's in_polygon).
  bool contains_2d(double x, double y) const;

 private:
  Vec3 origin_{0.0};
  Vec3 u_{1.0, 0.0, 0.0}, v_{0.0, 1.0, 0.0}, w_{0.0, 0.0, 1.0};
  std::vector<Vec2> points_;  // in the (u, v) frame at origin_
  Bounds bounds_;
  bool degenerate_ = false;
};

// The polygon module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const PolygonDesc& d);
std::unique_ptr<Shape> make_shape(const PolygonDesc& d);
bool tessellate(const PolygonDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const PolygonDesc& d);

}  // namespace lucent
