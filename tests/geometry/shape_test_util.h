// Helpers the shape tests share: all crossings of a ray, and vector comparison.
#pragma once

#include <gtest/gtest.h>

#include "core/geometry/shape.h"

namespace lucent::test {

inline LocalCrossings crossings(const Shape& s, const Vec3& o, const Vec3& d,
                                double tmin = -kInfinity, double tmax = kInfinity) {
  LocalCrossings out;
  s.intersect_all(Ray{o, d}, tmin, tmax, out);
  return out;
}

inline void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

}  // namespace lucent::test
