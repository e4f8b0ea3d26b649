// POV-Ray `lathe`: a profile curve in the x-y plane (x = distance from the y
// axis; spline segments, see spline2d.h) revolved around the y axis; and
// POV-Ray `sor`, the surface of revolution whose squared radius is a cubic in
// y per segment (interpolating the points, with Catmull-Rom-like slopes),
// with flat caps unless open. Formulas follow POV-Ray 3.7's lathe.cpp and
// sor.cpp. Both intersect the ray re-centred on their bounding cylinder, so
// the polynomials keep the shape's own scale.
#pragma once

#include <vector>

#include "core/geometry/shape.h"
#include "core/geometry/spline2d.h"

namespace lucent {

class Lathe : public Shape {
 public:
  // Throws Error when the points do not make whole segments.
  Lathe(SplineKind kind, const std::vector<Vec2>& profile);

  // Up to six crossings per segment (a sextic for cubic and Bezier
  // splines): face 0, u = the spline parameter, v = the segment index.
  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  // POV-Ray: an odd number of profile crossings outwards from (r, y).
  bool inside(const Vec3& p) const override;
  // POV-Ray's normal: the profile's tangent turned by 90 degrees and
  // revolved (its sign follows the profile's direction).
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;
  bool inside_within_bounds() const override { return true; }

 private:
  std::vector<CubicSegment2> segments_;
  double r1_ = 0.0, r2_ = 0.0, h1_ = 0.0, h2_ = 0.0;
};

class Sor : public Shape {
 public:
  // `points` (r, y), at least four; the first and last only set slopes.
  // Throws Error for too few points or heights that do not increase.
  Sor(const std::vector<Vec2>& points, bool open);

  // Curve crossings: face 0, v = the segment index; base cap face 1, top cap face 2.
  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  // POV-Ray: within the height range and r^2 <= the first matching segment's.
  bool inside(const Vec3& p) const override;
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;
  bool inside_within_bounds() const override { return true; }

 private:
  struct Segment {
    double a, b, c, d;  // r^2 = ((a y + b) y + c) y + d
    double y0, y1;      // its height range
    double r0, r1;      // its radius range
  };
  std::vector<Segment> segments_;
  double r2_ = 0.0, h1_ = 0.0, h2_ = 0.0;
  double base_r2_ = 0.0, cap_r2_ = 0.0;
  bool open_;
};

// The lathe module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const LatheDesc& d);
std::unique_ptr<Shape> make_shape(const LatheDesc& d);
bool tessellate(const LatheDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const LatheDesc& d);

// The sor module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const SorDesc& d);
std::unique_ptr<Shape> make_shape(const SorDesc& d);
bool tessellate(const SorDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const SorDesc& d);

}  // namespace lucent
