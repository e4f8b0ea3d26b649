// Frame::from_normal_tangent: a shading frame that follows a tangent.
#include <cmath>

#include "core/bsdf/bsdf.h"

namespace lucent {

Frame Frame::from_normal_tangent(const Vec3& n, const Vec3& tangent) {
  // Gram-Schmidt: drop the tangent's component along n.
  Vec3 s = tangent - n * glm::dot(n, tangent);
  double len2 = glm::dot(s, s);
  if (!(len2 > 1e-18) || !std::isfinite(len2)) return from_normal(n);
  s /= std::sqrt(len2);
  return {s, glm::cross(n, s), n};
}

}  // namespace lucent
