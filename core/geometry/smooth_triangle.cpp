// Smooth triangle: Triangle's intersection with interpolated vertex normals;
// see smooth_triangle.h.
#include "core/geometry/smooth_triangle.h"

#include <cmath>

namespace lucent {

SmoothTriangle::SmoothTriangle(const Vec3& p0, const Vec3& n0, const Vec3& p1, const Vec3& n1,
                               const Vec3& p2, const Vec3& n2)
    : Triangle(p0, p1, p2), n_{n0, n1, n2} {
  bool all_positive = true, all_negative = true;
  for (Vec3& n : n_) {
    double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) {
      degenerate_ = true;
      n = face_normal_;
      continue;
    }
    n /= len;
    double side = glm::dot(n, face_normal_);
    all_positive = all_positive && side > 0.0;
    all_negative = all_negative && side < 0.0;
  }
  // POV-Ray 3.7 (Compute_Smooth_Triangle) rejects normals that straddle the face.
  if (!all_positive && !all_negative) degenerate_ = true;
}

Vec3 SmoothTriangle::normal(const Vec3& /*p*/, const LocalCrossing& c) const {
  Vec3 n = (1.0 - c.u - c.v) * n_[0] + c.u * n_[1] + c.v * n_[2];
  double len = glm::length(n);
  if (!(len > 0.0)) return face_normal_;
  return n / len;
}

}  // namespace lucent
