// Every analytic shape module, and the dispatch over ShapeDesc that the scene
// builder and the exporter use. A shape module is one header and source pair
// in core/geometry (sphere.h/.cpp, ...) that holds the shape's kernel (a
// Shape: intersections, inside test, normal, uv) and, for its description in
// core/desc/shape_desc.h, four functions:
//   void check(const XDesc&);              the description's checks (Error, no location)
//   std::unique_ptr<Shape> make_shape(const XDesc&);   checked and built for rendering
//   bool tessellate(const XDesc&, const TessellateOptions&, TriMesh&, std::string& note);
//   int crossing_bound(const XDesc&);      most surface crossings of one line
// The functions below visit the ShapeDesc variant and call those overloads,
// so a variant alternative without a module is a compile error here. CSG and
// mesh references hold other objects and are the caller's.
#pragma once

#include <memory>
#include <string>

#include "core/desc/scene_desc.h"
#include "core/geometry/blob.h"
#include "core/geometry/box.h"
#include "core/geometry/cone.h"
#include "core/geometry/cylinder.h"
#include "core/geometry/disc.h"
#include "core/geometry/height_field.h"
#include "core/geometry/lathe.h"
#include "core/geometry/plane.h"
#include "core/geometry/polygon.h"
#include "core/geometry/prism.h"
#include "core/geometry/quadric.h"
#include "core/geometry/shape_checks.h"
#include "core/geometry/smooth_triangle.h"
#include "core/geometry/sphere.h"
#include "core/geometry/superellipsoid.h"
#include "core/geometry/torus.h"
#include "core/geometry/triangle.h"
#include "core/mesh/tri_mesh.h"

namespace lucent {

// The analytic shape, checked and built (throws Error without a location;
// the caller adds the object's). Throws for CSG and mesh references.
std::unique_ptr<Shape> build_shape(const ShapeDesc& shape);

// Tessellates `shape` in its object space into `out` (appended). Returns
// false when the shape kind is not tessellated here (CSG and mesh references
// are the caller's; a quadric without a region is skipped), with the reason in
// `note`. Blobs and quadrics are polygonized (core/mesh/polygonize.h).
// A non-empty `note` with true is an approximation worth a warning (a plane's
// finite square, a polygon's holes). Throws Error for malformed parameters.
bool tessellate_shape(const ShapeDesc& shape, const TessellateOptions& options, TriMesh& out,
                      std::string& note);

// The most surface crossings one line can have with the shape; CSG sums its
// children's (capped at kUnknownCrossings); a mesh reference is unknown.
int shape_crossing_bound(const ShapeDesc& shape);

}  // namespace lucent
