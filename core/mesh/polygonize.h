// Polygonizing implicit surfaces (POV-Ray blob and quadric, for the export's
// tessellation): marching tetrahedra over a regular grid, six tetrahedra per
// cell around its main diagonal (the Kuhn split, so neighbouring cells agree
// on their shared faces and the surface has no cracks). Vertices on shared
// edges are shared; normals follow the field's gradient.
#pragma once

#include <functional>

#include "core/math/bounds.h"
#include "core/mesh/tri_mesh.h"

namespace lucent {

// Appends to `out` the surface f = 0 within `box`, sampled on an n x n x n
// grid (n >= 1), with triangles facing where f > 0 (f < 0 is inside).
void polygonize(const std::function<double(const Vec3&)>& f, const Bounds& box, int n, TriMesh& out);

}  // namespace lucent
