// Cutting a triangle mesh to the part where a point predicate holds (the
// export's CSG and clipped_by): triangles wholly kept stay, wholly dropped
// go, and one that straddles the boundary is cut along it, the crossing on
// each straddling edge found by bisection of the predicate. Crossings are
// shared by the triangles on either side of an edge, so the cut leaves no
// cracks; its accuracy is the tessellation's (a boundary crossing a
// triangle without crossing its edges is not seen).
#pragma once

#include <functional>

#include "core/mesh/tri_mesh.h"

namespace lucent {

// Keeps the part of `m` where keep(p) is true; `iterations` bisection steps
// place each crossing (to 2^-iterations of its edge).
void clip_mesh(TriMesh& m, const std::function<bool(const Vec3&)>& keep, int iterations = 24);

}  // namespace lucent
