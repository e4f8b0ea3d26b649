// Tests for the general quadric (POV-Ray's quadric { }): crossings, the
// tangent-is-a-miss rule, the linear case, inside and normals.
#include "core/geometry/quadric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/base/error.h"

namespace lucent {
namespace {

LocalCrossings cross(const Quadric& q, const Vec3& o, const Vec3& d) {
  LocalCrossings out;
  q.intersect_all({o, d}, 0.0, 1e30, out);
  return out;
}

TEST(Quadric, UnitSphereAsAQuadric) {
  Quadric q({1, 1, 1}, {0, 0, 0}, {0, 0, 0}, -1);
  LocalCrossings c = cross(q, {0, 0, -5}, {0, 0, 1});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 4.0, 1e-12);
  EXPECT_NEAR(c[1].t, 6.0, 1e-12);
  Vec3 n = q.normal({0, 0, -1}, c[0]);
  EXPECT_NEAR(n.z, -1.0, 1e-12);
  EXPECT_TRUE(q.inside({0.5, 0.5, 0.5}));
  EXPECT_FALSE(q.inside({1, 1, 0}));
}

TEST(Quadric, TangentRayMissesAsInPovRay) {
  Quadric q({1, 1, 1}, {0, 0, 0}, {0, 0, 0}, -1);
  EXPECT_TRUE(cross(q, {1, 0, -5}, {0, 0, 1}).empty());  // touches x = 1
}

TEST(Quadric, MixedTermsAndInfiniteCylinder) {
  // x^2 + y^2 - 1 = 0 (Cylinder_Z of shapes_old.inc): a ray along z never meets it.
  Quadric cyl({1, 1, 0}, {0, 0, 0}, {0, 0, 0}, -1);
  EXPECT_TRUE(cross(cyl, {0, 0, -5}, {0, 0, 1}).empty());
  EXPECT_EQ(cross(cyl, {-5, 0, 3}, {1, 0, 0}).size(), 2u);
  // The hyperbolic paraboloid z = xy written as xy - z = 0: D = 1, I = -1.
  Quadric saddle({0, 0, 0}, {1, 0, 0}, {0, 0, -1}, 0);
  LocalCrossings c = cross(saddle, {2, 3, -10}, {0, 0, 1});
  ASSERT_EQ(c.size(), 1u);  // linear along z: one root, at z = 6
  EXPECT_NEAR(c[0].t, 16.0, 1e-12);
  Vec3 n = saddle.normal({2, 3, 6}, c[0]);  // gradient (y, x, -1) = (3, 2, -1)
  EXPECT_NEAR(n.x, 3.0 / std::sqrt(14.0), 1e-12);
  EXPECT_NEAR(n.z, -1.0 / std::sqrt(14.0), 1e-12);
}

TEST(Quadric, InsideFlipsAtEveryCrossing) {
  Quadric q({1, -1, 2}, {0.3, -0.2, 0.5}, {0.1, 0.2, -0.3}, -0.7);  // a hyperboloid
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    Vec3 o(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
    for (const LocalCrossing& c : cross(q, o, d)) {
      Vec3 p = o + c.t * d;
      double eps = 1e-6 / glm::length(d);
      EXPECT_NE(q.inside(o + (c.t - eps) * d), q.inside(o + (c.t + eps) * d)) << i;
      EXPECT_NEAR(q.value(p), 0.0, 1e-9 * (1.0 + glm::dot(p, p)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(Quadric, BadCoefficientsThrow) {
  EXPECT_THROW(Quadric({0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 1), Error);
  EXPECT_THROW(Quadric({NAN, 0, 0}, {0, 0, 0}, {0, 0, 0}, 1), Error);
}

}  // namespace
}  // namespace lucent
