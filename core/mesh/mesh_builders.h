// The building blocks that shape modules tessellate themselves with: grids
// that wrap, surfaces of revolution, flat polygons and faces, frames along an
// axis. Every builder appends to a TriMesh, outward-facing with per-vertex
// normals (tri_mesh.h).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/math/transform.h"
#include "core/math/types.h"
#include "core/mesh/tri_mesh.h"

namespace lucent {

using Profile = std::vector<Vec2>;  // (r, y) points of a surface of revolution

// Appends triangle (a, b, c) unless two of its corners are one vertex (a pole).
void add_triangle(TriMesh& m, uint32_t a, uint32_t b, uint32_t c);

// Area-weighted face normals summed into the vertices from `first_vertex` on,
// over the triangles from `first_index` on.
void compute_normals(TriMesh& m, size_t first_vertex, size_t first_index);

// A smooth surface over a grid: `cols` columns that wrap around, rows
// 0..rows-1 (row rows-1 joins row 0 when `wrap_rows`); f(i, j) gives the
// point, pole(j) says a row is one point. Quads (i, j)-(i+1, j+1) become
// triangles (a, c, b), (a, d, c).
void add_surface(TriMesh& m, int cols, int rows, bool wrap_rows,
                 const std::function<Vec3(int, int)>& f, const std::function<bool(int)>& pole);

// Revolves a profile about the y axis (x = r cos phi, z = r sin phi); r = 0
// points are poles; `closed` joins the last point to the first.
void revolve(TriMesh& m, const Profile& p, int segments, bool closed = false);

// The profile with n - 1 points inserted evenly between each pair.
Profile refine(const Profile& p, int n);

// A rotation and translation taking the y axis to `axis` at `origin`.
Transform frame_to(const Vec3& origin, const Vec3& axis);

// Appends `part` moved by `t`.
void append_moved(TriMesh& out, TriMesh part, const Transform& t);

// Flips a closed part built with an unknown orientation so it faces outward.
void orient_outward(TriMesh& m);

// A flat polygon with its own vertices, all with normal n.
void add_flat(TriMesh& m, const std::vector<Vec3>& pts, const Vec3& n);

// A flat n x n grid over the parallelogram origin + [0, 1] du + [0, 1] dv,
// facing du x dv.
void add_grid_face(TriMesh& m, const Vec3& origin, const Vec3& du, const Vec3& dv, int n);

// A cylinder or cone frustum from `base` (radius r0) to `cap` (radius r1):
// its side, split n times along its length, and flat caps unless `open`.
void add_cone_frustum(const Vec3& base, double r0, const Vec3& cap, double r1, bool open, int segs,
                      int n, TriMesh& m);

}  // namespace lucent
