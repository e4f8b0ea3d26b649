// The plain descriptions of POV-Ray's analytic shapes, as importers write them
// (object space, before any transform). Each one's validation, construction
// for rendering and tessellation live in its module in core/geometry
// (core/geometry/shapes.h lists them); CSG and mesh references, which hold
// other objects, are in scene_desc.h.
#pragma once

#include <vector>

#include "core/math/types.h"

namespace lucent {

// The spline kinds of POV-Ray's prism and lathe.
enum class SplineKind { Linear, Quadratic, Cubic, Bezier };

struct SphereDesc { Vec3 center{0.0}; double radius = 1.0; };
struct PlaneDesc { Vec3 normal{0.0, 1.0, 0.0}; double distance = 0.0; };  // n.p = d, n unit
struct BoxDesc { Vec3 corner1{-1.0}; Vec3 corner2{1.0}; };
struct CylinderDesc { Vec3 base{0.0}; Vec3 cap{0.0, 1.0, 0.0}; double radius = 1.0; bool open = false; };
struct ConeDesc {
  Vec3 base{0.0}; double base_radius = 1.0;
  Vec3 cap{0.0, 1.0, 0.0}; double cap_radius = 0.0;
  bool open = false;
};
struct DiscDesc { Vec3 center{0.0}; Vec3 normal{0.0, 1.0, 0.0}; double radius = 1.0; double hole_radius = 0.0; };
// POV-Ray torus: in the x-z plane around the y axis.
struct TorusDesc { double major = 1.0; double minor = 0.25; };
struct TriangleDesc { Vec3 p[3]; };
struct SmoothTriangleDesc { Vec3 p[3]; Vec3 n[3]; };
// POV-Ray polygon: its points with every sub-polygon closed by an exact copy
// of its first point (the importer closes an open one, as POV-Ray does).
struct PolygonDesc { std::vector<Vec3> points; };
// POV-Ray prism: outline points (x, z) in POV-Ray's order for the spline kind.
struct PrismDesc {
  SplineKind spline = SplineKind::Linear;
  bool conic = false;
  double height1 = 0.0, height2 = 1.0;
  std::vector<Vec2> points;
  bool open = false;
};
// POV-Ray lathe: profile points (r, y).
struct LatheDesc { SplineKind spline = SplineKind::Linear; std::vector<Vec2> points; };
// POV-Ray sor: profile points (r, y), heights increasing.
struct SorDesc { std::vector<Vec2> points; bool open = false; };
// POV-Ray superellipsoid { <e, n> }: (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1.
struct SuperellipsoidDesc { double e = 1.0; double n = 1.0; };
// POV-Ray blob: spherical and cylindrical components whose fields
// strength * (1 - (d / radius)^2)^2 add up; the surface is where the sum
// equals the threshold.
struct BlobComponentDesc {
  bool cylinder = false;
  Vec3 a{0.0}, b{0.0};  // sphere: centre a; cylinder: axis from a to b
  double radius = 1.0;
  double strength = 1.0;
};
struct BlobDesc { double threshold = 1.0; std::vector<BlobComponentDesc> components; };
// POV-Ray height_field: heights in POV-Ray's 0..65535 units, width x depth,
// row-major from the image's top row; the field fills <0,0,0> .. <1,1,1>.
struct HeightFieldDesc {
  int width = 0, depth = 0;
  std::vector<double> heights;
  bool smooth = false;
  double water_level = 0.0;  // 0..1
};
// POV-Ray quadric: A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J.
struct QuadricDesc { Vec3 square{0.0}; Vec3 mixed{0.0}; Vec3 linear{0.0}; double constant = 0.0; };

}  // namespace lucent
