// The checks that shape modules share, each message written once: the
// description's check() (what an importer can get wrong) and the shape's
// constructor (its own invariants) call the same function where they test the
// same thing, so the builder, the tessellation and the kernel all say it the
// same way.
#pragma once

#include <cstddef>

#include "core/math/types.h"
#include "core/mesh/tri_mesh.h"

namespace lucent {

// What crossing_bound() returns for a shape with no small bound (a line may
// cross a lathe, a blob or a height field many times).
constexpr int kUnknownCrossings = 256;

// Throws Error("<what> must be positive") unless v is finite and > 0.
void require_positive(double v, const char* what);
// Throws unless the normal has a finite, non-zero length.
void require_plane_normal(const Vec3& normal);
void require_disc_normal(const Vec3& normal);
// Superellipsoid exponents: finite and > 0.
void require_exponents(double e, double n);
// A sor has at least four profile points.
void require_sor_points(size_t count);
// A height field has at least 2 x 2 heights, width * depth of them.
void require_height_field_size(int width, int depth, size_t heights);

// How many times flat and straight parts are split along each edge: finely
// when the export cuts CSG along the triangles (TessellateOptions::fine).
int fine_splits(const TessellateOptions& o);

}  // namespace lucent
