// Ideal specular directions: mirror reflection and Snell refraction (Heckbert's
// form, as in the seed: T = eta D + N (eta cos1 - sqrt(1 + eta^2 (cos1^2 - 1)))).
#pragma once

#include <cmath>

#include "core/math/types.h"

namespace lucent {

// R = D - 2 (D.N) N, normalised. D is the incoming direction, N any unit normal.
inline Vec3 reflect_direction(const Vec3& d, const Vec3& n) {
  return glm::normalize(d - 2.0 * glm::dot(d, n) * n);
}

// Refraction of unit direction `d` through a surface whose unit normal `n`
// faces the incoming ray (d.n <= 0), with eta = n_from / n_to. Returns false on
// total internal reflection (negative radicand), leaving `t` untouched.
inline bool refract_direction(const Vec3& d, const Vec3& n, double eta, Vec3& t) {
  double cos_i = -glm::dot(d, n);
  double k = 1.0 + eta * eta * (cos_i * cos_i - 1.0);
  if (k < 0.0) return false;
  t = glm::normalize(eta * d + (eta * cos_i - std::sqrt(k)) * n);
  return true;
}

}  // namespace lucent
