// Smooth triangle: Triangle's intersection with interpolated vertex normals;
// see smooth_triangle.h.
#include "core/geometry/smooth_triangle.h"

#include <cmath>
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"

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

void check(const SmoothTriangleDesc&) {}

std::unique_ptr<Shape> make_shape(const SmoothTriangleDesc& d) {
  return std::make_unique<SmoothTriangle>(d.p[0], d.n[0], d.p[1], d.n[1], d.p[2], d.n[2]);
}

bool tessellate(const SmoothTriangleDesc& d, const TessellateOptions& /*o*/, TriMesh& m, std::string& note) {
  Vec3 fn = glm::cross(d.p[1] - d.p[0], d.p[2] - d.p[0]);
  if (!(glm::length(fn) > 0.0)) return note = "degenerate triangle skipped", false;
  uint32_t b = uint32_t(m.positions.size());
  for (int k = 0; k < 3; ++k) {
    m.positions.push_back(d.p[k]);
    double len = glm::length(d.n[k]);
    m.normals.push_back(len > 0.0 ? d.n[k] / len : glm::normalize(fn));
  }
  m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
  return true;
}

int crossing_bound(const SmoothTriangleDesc&) { return 1; }

}  // namespace lucent
