// TriMesh, the triangle mesh that shapes tessellate themselves into (each
// shape module's tessellate(), core/geometry/shapes.h) for a host
// application's importer (lucent_scene_export) and the glTF writer, and the
// options that control it. A shape is made in its own object space,
// outward-facing (counter-clockwise seen from outside) with per-vertex
// normals; `detail` scales the segment counts. Curved surfaces are
// approximations: a sphere's vertices lie on it, its faces inside it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/math/bounds.h"
#include "core/math/transform.h"

namespace lucent {

struct TriMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;      // one per position, unit
  std::vector<uint32_t> indices;  // 3 per triangle

  size_t triangle_count() const { return indices.size() / 3; }
  // Appends `other` (its indices shifted); the second form takes it over when
  // this mesh is empty.
  void append(const TriMesh& other);
  void append(TriMesh&& other);
  // Moves the mesh by `t`: points, normals (inverse transpose, renormalised)
  // and, when `t` mirrors (negative determinant), the triangles' winding so
  // they stay outward-facing.
  void transform(const Transform& t);
  // Reverses every triangle's winding and negates the normals.
  void flip();
  // Keeps only the triangles `keep(i)` says yes to (vertices are kept).
  template <class F>
  void filter_triangles(F&& keep) {
    std::vector<uint32_t> kept;
    kept.reserve(indices.size());
    for (size_t t = 0; t < triangle_count(); ++t)
      if (keep(t))
        kept.insert(kept.end(), indices.begin() + long(3 * t), indices.begin() + long(3 * t + 3));
    indices.swap(kept);
  }
  Vec3 centroid(size_t triangle) const {
    return (positions[indices[3 * triangle]] + positions[indices[3 * triangle + 1]] +
            positions[indices[3 * triangle + 2]]) /
           3.0;
  }
};

struct TessellateOptions {
  int detail = 1;                // >= 1: multiplies the segment counts
  double plane_half_size = 1e3;  // a plane becomes a square this far from its centre,
  Vec3 plane_center{0.0};        // which is this point (object space) projected onto the plane,
  int plane_grid = 1;            // split into plane_grid x plane_grid squares
  // Flat and straight parts (box faces, caps, cylinder sides) split finely,
  // so that culling triangles by their centres (CSG) follows the cut closely.
  bool fine = false;
  // Where an unbounded implicit surface (quadric) is polygonized, in object
  // space; empty: such shapes are skipped.
  Bounds region;
};

// The number of segments around a full circle at `detail` (32 * detail, capped).
int circle_segments(int detail);

// Sets every normal to the area-weighted average of its faces' normals.
void smooth_normals(TriMesh& m);

// The signed volume enclosed by a (closed) mesh: positive when outward-facing.
double signed_volume(const TriMesh& m);

// Triangulates a simple planar polygon (no repeated closing point) by ear
// clipping in the plane with normal `n`: indices into `points`, appended to
// `out`, counter-clockwise seen from the side `n` points to.
void triangulate_polygon(const std::vector<Vec3>& points, const Vec3& n,
                         std::vector<uint32_t>& out);

}  // namespace lucent
