// Shape: the interface of one analytic primitive in its own local space.
// Every shape reports all its surface crossings along a ray (for CSG and for
// transparent objects), an inside test (for CSG membership), and, in a second
// phase and only for the hit that won, its normal and uv at a point.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/desc/shape_desc.h"
#include "core/math/bounds.h"
#include "core/math/ray.h"
#include "core/math/types.h"
#include "core/mesh/tri_mesh.h"

namespace lucent {

// One crossing of a ray with a surface. `face` is shape-specific (for example
// 0 = side, 1 = base cap, 2 = top cap) and tells normal() which formula to use.
// `u`, `v` carry per-crossing data a shape needs later (barycentrics for a
// triangle); shapes that do not need them leave them 0.
struct LocalCrossing {
  double t = 0.0;
  int face = 0;
  double u = 0.0;
  double v = 0.0;
};

using LocalCrossings = std::vector<LocalCrossing>;

class Shape {
 public:
  virtual ~Shape() = default;

  // Appends every crossing with tmin < t < tmax of the local-space ray, in
  // increasing t. The direction need not be unit length; t is the parameter of
  // the ray as given. A tangent ray gives one crossing at its double root.
  virtual void intersect_all(const Ray& ray, double tmin, double tmax,
                             LocalCrossings& out) const = 0;
  // True when p lies inside the solid. Surfaces with no inside (triangle,
  // disc) follow POV-Ray: the half-space behind their normal.
  virtual bool inside(const Vec3& p) const = 0;
  // Outward unit normal at a point on the surface, for the crossing that found it.
  virtual Vec3 normal(const Vec3& p, const LocalCrossing& c) const = 0;
  // Local-space bounds; Bounds::infinite() for unbounded shapes such as a plane.
  virtual Bounds bounds() const = 0;
  // True when inside() is false everywhere outside bounds() (padded by a
  // relative 1e-6): true for the closed solids, false for the half-spaces of
  // triangles, discs and planes and where it is not known.
  virtual bool inside_within_bounds() const { return false; }
  // Surface parameterisation (for uv-mapped textures); (0, 0) when undefined.
  virtual Vec2 uv(const Vec3& /*p*/, const LocalCrossing& /*c*/) const { return {0.0, 0.0}; }
};

}  // namespace lucent
