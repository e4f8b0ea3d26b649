// POV-Ray `height_field`: a grid of heights (POV-Ray's 0..65535 units) over
// the unit square, each cell split into two triangles, in the box
// <0, 0, 0> .. <1, 1, 1> (x across the image, z up the image from its bottom
// row, y = height / 65536). `smooth` blends per-vertex normals; points below
// water_level are never hit and count as inside. Follows POV-Ray 3.7's
// hfield.cpp; the ray walks the cells it crosses (a 2D grid traversal).
#pragma once

#include <vector>

#include "core/geometry/shape.h"

namespace lucent {

class HeightField : public Shape {
 public:
  // `heights` row-major, width x depth, row 0 the image's top row (as read);
  // water_level in 0..1. Throws Error for fewer than 2 x 2 heights.
  HeightField(int width, int depth, const std::vector<double>& heights, bool smooth,
              double water_level);

  // face 0: a cell's lower triangle, 1: its upper; u, v: the cell.
  void intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const override;
  bool inside(const Vec3& p) const override;
  Vec3 normal(const Vec3& p, const LocalCrossing& c) const override;
  Bounds bounds() const override;

  // The height at a grid vertex, in POV-Ray's units (x along the width, z
  // from the image's bottom row).
  double at(int x, int z) const { return map_[size_t(z) * size_t(w_) + size_t(x)]; }

 private:
  // The crossings of the cell's two triangles within the ray's stretch s0..s1
  // over the cell (and the caller's tmin..tmax).
  void cell_crossings(int x, int z, const Vec3& o, const Vec3& d, double s0, double s1, double tmin,
                      double tmax, LocalCrossings& out) const;
  Vec3 vertex_normal(int x, int z) const;

  int w_, h_;                  // vertices along x and z
  std::vector<double> map_;    // [z][x]
  std::vector<Vec3> normals_;  // smooth: per vertex, quantised as POV-Ray's
  double ylo_, yhi_;           // the bounding slab, in height units
  double water_;
  bool smooth_;
};

// The height_field module (core/geometry/shapes.h): the description's checks, the
// shape built for rendering, its tessellation for export, and the most
// surface crossings one line can have with it.
void check(const HeightFieldDesc& d);
std::unique_ptr<Shape> make_shape(const HeightFieldDesc& d);
bool tessellate(const HeightFieldDesc& d, const TessellateOptions& o, TriMesh& out, std::string& note);
int crossing_bound(const HeightFieldDesc& d);

}  // namespace lucent
