// POV-Ray `prism`: a closed outline in the x-z plane (spline segments, see
// spline2d.h) swept along y between two heights, either straight
// (linear_sweep) or towards the origin (conic_sweep: the outline scaled by y),
// with flat caps unless open. Formulas follow POV-Ray 3.7's prism.cpp.
#pragma once

#include <vector>

#include "core/geometry/shape.h"
#include "core/geometry/spline2d.h"

namespace lucent {

class Prism : public Shape {
 public:
  // `outline` as for prism_segments (u, v) = (x, z); heights in either order.
  // Throws Error when the points do not make whole segments.
  Prism(SplineKind kind, bool conic, double height1, double height2,
        const std::vector<Vec2>& outline, bool open);

  // Side crossings: face 0, u = the spline parameter, v = the segment index;
  // base cap: face 1; top cap: face 2.
  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  // POV-Ray: h1 <= y < h2 and the (scaled) point enclosed by the outline.
  bool inside(const Vec3& p) const override;
  // POV-Ray's normal: across the spline's tangent on the sides (its sign
  // follows the outline's direction), +y on the caps.
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;
  bool inside_within_bounds() const override { return true; }

  const std::vector<CubicSegment2>& segments() const { return segments_; }

 private:
  bool in_outline(double u, double v) const;

  std::vector<CubicSegment2> segments_;
  Vec2 lo_{0.0}, hi_{0.0};  // outline's bounding rectangle
  double h1_, h2_;
  bool conic_;
  bool open_;
};

// The prism module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const PrismDesc& d);
std::unique_ptr<Shape> make_shape(const PrismDesc& d);
bool tessellate(const PrismDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const PrismDesc& d);

}  // namespace lucent
