// The shared shape checks of shape_checks.h.
#include "core/geometry/shape_checks.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/error.h"

namespace lucent {

namespace {

void require_unit_able(const Vec3& normal, const char* message) {
  double len = glm::length(normal);
  if (!(len > 0.0) || !std::isfinite(len)) throw Error(message);
}

}  // namespace

void require_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) throw Error(std::string(what) + " must be positive");
}

void require_plane_normal(const Vec3& normal) {
  require_unit_able(normal, "plane normal must be non-zero");
}

void require_disc_normal(const Vec3& normal) {
  require_unit_able(normal, "disc normal must be non-zero");
}

void require_exponents(double e, double n) {
  if (!(e > 0.0) || !(n > 0.0) || !std::isfinite(e) || !std::isfinite(n))
    throw Error("superellipsoid exponents must be positive");
}

void require_sor_points(size_t count) {
  if (count < 4) throw Error("sor needs at least four points");
}

void require_height_field_size(int width, int depth, size_t heights) {
  if (width < 2 || depth < 2 || heights != size_t(width) * size_t(depth))
    throw Error("height_field needs at least 2 x 2 heights");
}

int fine_splits(const TessellateOptions& o) {
  return o.fine ? 16 * std::max(1, o.detail) : 1;
}

}  // namespace lucent
