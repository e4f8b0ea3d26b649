// POV-Ray `blob`: spherical and cylindrical components, each with the field
//   strength * (1 - d^2 / radius^2)^2   for d < radius, 0 beyond,
// where d is the distance to the centre (sphere) or to the axis segment
// (cylinder: a body and two hemispherical ends, as POV-Ray 3.7's blob.cpp
// splits it). The surface is where the summed field equals the threshold;
// inside is where it exceeds threshold - 1e-6. Along a ray every piece's field
// is a quartic on an interval, so each stretch between interval ends is one
// quartic, solved exactly.
#pragma once

#include <vector>

#include "core/geometry/shape.h"

namespace lucent {

struct BlobComponent {
  bool cylinder = false;
  Vec3 a{0.0}, b{0.0};  // sphere: centre a; cylinder: axis a to b
  double radius = 1.0;
  double strength = 1.0;
};

class Blob : public Shape {
 public:
  // Components with a non-positive radius are dropped; a cylinder whose ends
  // coincide becomes a sphere.
  Blob(const std::vector<BlobComponent>& components, double threshold);

  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  bool inside(const Vec3& p) const override;
  // Down the field's gradient.
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;

  double field(const Vec3& p) const;

 private:
  struct Piece {
    int kind;       // 0 sphere / hemisphere around `centre`, 1 cylinder body
    Vec3 centre;    // sphere centre; body: axis start
    Vec3 axis;      // unit axis (body and hemispheres)
    double length;  // body length
    int side;   // hemispheres: -1 base (behind the start), +1 apex (past the end), 0 whole sphere
    double r2;  // radius^2
    double c0, c1, c2;  // field = (c0 d^2 + c1) d^2 + c2
  };
  // d^2 at p for the piece, or a negative value outside its domain.
  double distance2(const Piece& q, const Vec3& p) const;

  std::vector<Piece> pieces_;
  double threshold_;
  Bounds bounds_;
};

// The blob module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const BlobDesc& d);
std::unique_ptr<Shape> make_shape(const BlobDesc& d);
bool tessellate(const BlobDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const BlobDesc& d);

}  // namespace lucent
