// Tests for the sphere and for the stable quadratic solver the quadric shapes
// share: tangent rays, hits and misses, entering/leaving pairs, normals,
// inside tests, clipping, non-unit directions, accuracy far away, uv, bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/base/error.h"
#include "core/geometry/sphere.h"

#include "tests/geometry/shape_test_util.h"

namespace lucent {
namespace {

using test::crossings;
using test::expect_vec_near;

// ---- the solver ----

TEST(StableQuadratic, WidelySeparatedRootsKeepFullPrecision) {
  // (t - 1e-10)(t - 1e10) = t^2 - (1e10 + 1e-10) t + 1: the textbook formula
  // loses the small root entirely to cancellation.
  double a = 1.0, h = -0.5 * (1e10 + 1e-10), c = 1.0;
  double roots[2];
  ASSERT_EQ(stable_quadratic_roots(a, h, c, accurate_discriminant(a, h, c), 0.0, roots), 2);
  EXPECT_NEAR(roots[0], 1e-10, 1e-24);
  EXPECT_NEAR(roots[1], 1e10, 1e-5);
}

TEST(StableQuadratic, OrderTangentLinearAndNegativeLeadingCoefficient) {
  double roots[2];
  // -(t - 1)(t - 3) = -t^2 + 4t - 3: a < 0, roots still increasing.
  ASSERT_EQ(stable_quadratic_roots(-1.0, 2.0, -3.0, 4.0 - 3.0, 0.0, roots), 2);
  EXPECT_DOUBLE_EQ(roots[0], 1.0);
  EXPECT_DOUBLE_EQ(roots[1], 3.0);
  // (t - 2)^2 with a discriminant just off zero, inside the tolerance: one root.
  ASSERT_EQ(stable_quadratic_roots(1.0, -2.0, 4.0, 1e-15, 1e-14, roots), 1);
  EXPECT_DOUBLE_EQ(roots[0], 2.0);
  // The same discriminant outside the tolerance: two roots either side of 2.
  ASSERT_EQ(stable_quadratic_roots(1.0, -2.0, 4.0 - 1e-12, 1e-12, 0.0, roots), 2);
  EXPECT_LT(roots[0], 2.0);
  EXPECT_GT(roots[1], 2.0);
  // Negative beyond the tolerance: none.
  EXPECT_EQ(stable_quadratic_roots(1.0, 0.0, 1.0, -1.0, 1e-14, roots), 0);
  // a = 0: the linear equation 2 * 2 t - 8 = 0.
  ASSERT_EQ(stable_quadratic_roots(0.0, 2.0, -8.0, 4.0, 0.0, roots), 1);
  EXPECT_DOUBLE_EQ(roots[0], 2.0);
}

TEST(StableQuadratic, AccurateDiscriminantSurvivesCancellation) {
  // h^2 and a c agree to about 16 digits; the difference is exactly 2^-60.
  double a = 1.0 + std::ldexp(1.0, -30), c = 1.0 - std::ldexp(1.0, -30);
  double h = 1.0;  // h^2 - a c = 2^-60
  EXPECT_DOUBLE_EQ(accurate_discriminant(a, h, c), std::ldexp(1.0, -60));
}

// ---- the sphere ----

TEST(Sphere, SeedTangentRayGivesOneCrossing) {
  Sphere s(Vec3(0.0), 1.0);
  Vec3 o(-3.0, 1.0, 0.0), d(0.8, -0.6, 0.0);
  LocalCrossings hits = crossings(s, o, d, 0.0, kInfinity);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].t, 3.0, 1e-12);
  expect_vec_near(o + hits[0].t * d, Vec3(-0.6, -0.8, 0.0), 1e-12);
  // The tangent point's normal is the radial direction.
  expect_vec_near(s.normal(o + hits[0].t * d, hits[0]), Vec3(-0.6, -0.8, 0.0), 1e-12);
}

TEST(Sphere, TangentRayWithScaledDirectionAndOffsetCenter) {
  Vec3 center(10.0, -4.0, 2.5);
  Sphere s(center, 2.0);
  double k = 7.0;
  Vec3 o = center + Vec3(-6.0, 2.0, 0.0), d = k * Vec3(0.8, -0.6, 0.0);
  LocalCrossings hits = crossings(s, o, d);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].t, 6.0 / k, 1e-12);
  expect_vec_near(o + hits[0].t * d, center + Vec3(-1.2, -1.6, 0.0), 1e-12);
}

TEST(Sphere, TangentRaysInArbitraryOrientationsGiveOneCrossing) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    Vec3 center(5.0 * u(rng), 5.0 * u(rng), 5.0 * u(rng));
    double r = 0.1 + 3.0 * std::abs(u(rng));
    Vec3 n = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
    Vec3 along = glm::normalize(glm::cross(n, Vec3(u(rng), u(rng), u(rng))));
    Vec3 p = center + r * n;
    Vec3 d = std::exp(3.0 * u(rng)) * along;
    double tau = 0.5 + std::abs(u(rng));
    LocalCrossings hits = crossings(Sphere(center, r), p - tau * d, d);
    ASSERT_EQ(hits.size(), 1u) << "case " << i;
    EXPECT_NEAR(hits[0].t, tau, 1e-6);
  }
}

TEST(Sphere, HitGivesEnteringThenLeavingWithOutwardNormals) {
  Sphere s(Vec3(1.0, 2.0, 3.0), 2.0);
  Vec3 o(-5.0, 2.0, 3.0), d(1.0, 0.0, 0.0);
  LocalCrossings hits = crossings(s, o, d);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_DOUBLE_EQ(hits[0].t, 4.0);
  EXPECT_DOUBLE_EQ(hits[1].t, 8.0);
  Vec3 n0 = s.normal(o + hits[0].t * d, hits[0]);
  Vec3 n1 = s.normal(o + hits[1].t * d, hits[1]);
  expect_vec_near(n0, Vec3(-1.0, 0.0, 0.0), 1e-15);
  expect_vec_near(n1, Vec3(1.0, 0.0, 0.0), 1e-15);
  EXPECT_LT(glm::dot(n0, d), 0.0);  // entering
  EXPECT_GT(glm::dot(n1, d), 0.0);  // leaving
}

TEST(Sphere, MissesBehindAndBeside) {
  Sphere s(Vec3(0.0), 1.0);
  EXPECT_TRUE(crossings(s, Vec3(-3.0, 1.0001, 0.0), Vec3(1.0, 0.0, 0.0)).empty());
  EXPECT_TRUE(crossings(s, Vec3(3.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), 0.0, kInfinity).empty());
  EXPECT_TRUE(crossings(s, Vec3(3.0, 0.0, 0.0), Vec3(0.0), 0.0, kInfinity).empty());
  // Just inside the silhouette: two crossings close together.
  EXPECT_EQ(crossings(s, Vec3(-3.0, 0.9999, 0.0), Vec3(1.0, 0.0, 0.0)).size(), 2u);
}

// Sphere::intersect_all settles clear misses (and spheres behind an outside
// origin) in plain double before its exact path: the rays here lie just past
// that test's margin (1e-12 of |oc|^2 + r^2) on the hit side, at scales from
// 1e-6 to 1e7 and far from the sphere, and must all still hit; rays just
// beyond the silhouette, or leaving the surface outward, must miss.
TEST(Sphere, CheapMissTestKeepsEveryHitNearTheSilhouette) {
  std::mt19937_64 rng(1234);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 4000; ++i) {
    double r = std::pow(10.0, -6.0 + 13.0 * std::abs(u(rng)));
    Vec3 center = r * Vec3(3.0 * u(rng), 3.0 * u(rng), 3.0 * u(rng));
    Vec3 n = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
    Vec3 along = glm::normalize(glm::cross(n, Vec3(u(rng), u(rng), u(rng))));
    double dist = r * std::pow(10.0, 4.0 * std::abs(u(rng)));  // up to 1e4 r away
    Vec3 d = std::exp(2.0 * u(rng)) * along;
    double inset = std::pow(10.0, -4.0 - 4.0 * std::abs(u(rng)));  // 1e-8 .. 1e-4
    Sphere s(center, r);
    // Closest approach (1 - inset) r from the centre: a hit.
    Vec3 p_in = center + (1.0 - inset) * r * n;
    ASSERT_EQ(crossings(s, p_in - dist / glm::length(d) * d, d).size(), 2u)
        << "case " << i << " r " << r << " inset " << inset;
    // Closest approach (1 + inset) r: a miss.
    Vec3 p_out = center + (1.0 + inset) * r * n;
    ASSERT_TRUE(crossings(s, p_out - dist / glm::length(d) * d, d).empty()) << "case " << i;
    // Starting on the surface: heading in leaves once, heading out never hits.
    Vec3 on = center + r * n;
    Vec3 in_dir = glm::normalize(-n + 0.5 * along);
    EXPECT_EQ(crossings(s, on + 1e-9 * r * in_dir, in_dir, 0.0, kInfinity).size(), 1u)
        << "case " << i;
    EXPECT_TRUE(crossings(s, on + 1e-9 * r * n, glm::normalize(n + 0.5 * along), 0.0,
                          kInfinity)
                    .empty())
        << "case " << i;
  }
}

TEST(Sphere, RayStartingInsideLeavesOnce) {
  Sphere s(Vec3(0.0), 2.0);
  Vec3 d(0.0, 0.0, -0.5);
  LocalCrossings hits = crossings(s, Vec3(0.0), d, 1e-9, kInfinity);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_DOUBLE_EQ(hits[0].t, 4.0);
  EXPECT_GT(glm::dot(s.normal(hits[0].t * d, hits[0]), d), 0.0);
  // The full line still sees both crossings, one behind.
  LocalCrossings all = crossings(s, Vec3(0.0), d);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_DOUBLE_EQ(all[0].t, -4.0);
}

TEST(Sphere, ClipsStrictlyToTheOpenInterval) {
  Sphere s(Vec3(0.0), 1.0);
  Vec3 o(-5.0, 0.0, 0.0), d(1.0, 0.0, 0.0);
  ASSERT_EQ(crossings(s, o, d).size(), 2u);
  LocalCrossings a = crossings(s, o, d, 4.0, kInfinity);  // t = 4 itself is excluded
  ASSERT_EQ(a.size(), 1u);
  EXPECT_DOUBLE_EQ(a[0].t, 6.0);
  LocalCrossings b = crossings(s, o, d, 0.0, 6.0);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_DOUBLE_EQ(b[0].t, 4.0);
  EXPECT_TRUE(crossings(s, o, d, 4.5, 5.5).empty());
}

TEST(Sphere, NonUnitDirectionScalesT) {
  Sphere s(Vec3(0.3, -0.2, 0.1), 1.5);
  Vec3 o(-4.0, 0.5, 2.0), d = glm::normalize(Vec3(1.0, -0.1, -0.4));
  LocalCrossings unit = crossings(s, o, d);
  ASSERT_EQ(unit.size(), 2u);
  for (double k : {0.01, 0.37, 3.0, 1e4}) {
    LocalCrossings scaled = crossings(s, o, k * d);
    ASSERT_EQ(scaled.size(), 2u);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(scaled[i].t, unit[i].t / k, 1e-12 * unit[i].t / k);
  }
}

TEST(Sphere, SmallSphereFarAwayIsStillHitAccurately) {
  // With c = |oc|^2 - r^2 and h^2 - a c this discriminant would be pure noise.
  Sphere s(Vec3(0.0, 0.0, 1e7), 1e-3);
  LocalCrossings hits = crossings(s, Vec3(5e-4, 0.0, 0.0), Vec3(0.0, 0.0, 1.0));
  ASSERT_EQ(hits.size(), 2u);
  double half = std::sqrt(1e-6 - 2.5e-7);
  EXPECT_NEAR(hits[0].t, 1e7 - half, 1e-8);
  EXPECT_NEAR(hits[1].t, 1e7 + half, 1e-8);
  EXPECT_TRUE(crossings(s, Vec3(1.001e-3, 0.0, 0.0), Vec3(0.0, 0.0, 1.0)).empty());
}

TEST(Sphere, InsideIsTheOpenBall) {
  Sphere s(Vec3(1.0, 0.0, 0.0), 2.0);
  EXPECT_TRUE(s.inside(Vec3(1.0, 0.0, 0.0)));
  EXPECT_TRUE(s.inside(Vec3(2.9, 0.0, 0.0)));
  EXPECT_FALSE(s.inside(Vec3(3.0, 0.0, 0.0)));  // on the surface: not inside, as in POV-Ray
  EXPECT_FALSE(s.inside(Vec3(3.1, 0.0, 0.0)));
  EXPECT_FALSE(s.inside(Vec3(-1.0, 0.1, 0.0)));
}

TEST(Sphere, NormalsAreUnitAndRadial) {
  Sphere s(Vec3(1.0, 2.0, 3.0), 0.5);
  for (Vec3 dir : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0.6, 0.0, -0.8), Vec3(-0.48, 0.6, 0.64)}) {
    Vec3 n = s.normal(s.center() + 0.5 * dir, LocalCrossing{});
    EXPECT_NEAR(glm::length(n), 1.0, 1e-15);
    expect_vec_near(n, dir, 1e-15);
  }
}

TEST(Sphere, UvFollowsPovRayUvMapping) {
  Sphere s(Vec3(5.0, 0.0, 0.0), 2.0);
  auto uv = [&](const Vec3& dir) { return s.uv(s.center() + 2.0 * dir, LocalCrossing{}); };
  EXPECT_NEAR(uv(Vec3(1, 0, 0)).x, 0.0, 1e-15);
  EXPECT_NEAR(uv(Vec3(1, 0, 0)).y, 0.5, 1e-15);
  EXPECT_NEAR(uv(Vec3(0, 0, 1)).x, 0.25, 1e-15);
  EXPECT_NEAR(uv(Vec3(-1, 0, 0)).x, 0.5, 1e-15);
  EXPECT_NEAR(uv(Vec3(0, 0, -1)).x, 0.75, 1e-15);
  EXPECT_NEAR(uv(Vec3(0, 1, 0)).y, 1.0, 1e-15);
  EXPECT_NEAR(uv(Vec3(0, -1, 0)).y, 0.0, 1e-15);
  EXPECT_NEAR(uv(Vec3(0, 1, 0)).x, 0.0, 1e-15);  // the pole: any u, POV-Ray uses 0
  Vec2 mid = uv(glm::normalize(Vec3(1.0, 1.0, 0.0)));
  EXPECT_NEAR(mid.y, 0.75, 1e-15);  // 45 degrees north
}

TEST(Sphere, BoundsAreTightAndContainTheSurface) {
  Sphere s(Vec3(-1.0, 2.0, 0.5), 3.0);
  Bounds b = s.bounds();
  expect_vec_near(b.lo, Vec3(-4.0, -1.0, -2.5), 0.0);
  expect_vec_near(b.hi, Vec3(2.0, 5.0, 3.5), 0.0);
  for (int i = 0; i < 200; ++i) {
    double th = 0.1 * i, ph = 0.37 * i;
    Vec3 p = s.center() +
             3.0 * Vec3(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], b.lo[k] - 1e-12);
      EXPECT_LE(p[k], b.hi[k] + 1e-12);
    }
  }
}

TEST(Sphere, ZeroRadiusIsNeverHitAndNegativeRadiusIsRejected) {
  Sphere s(Vec3(0.0), 0.0);
  EXPECT_TRUE(crossings(s, Vec3(-1.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0)).empty());
  EXPECT_FALSE(s.inside(Vec3(0.0)));
  EXPECT_THROW(Sphere(Vec3(0.0), -1.0), Error);
  EXPECT_THROW(Sphere(Vec3(0.0), std::nan("")), Error);
}

TEST(Sphere, AppendsAfterExistingCrossings) {
  Sphere s(Vec3(0.0), 1.0);
  LocalCrossings out{{-100.0, 7, 0.0, 0.0}};
  s.intersect_all(Ray{Vec3(0.0, 0.0, -2.0), Vec3(0.0, 0.0, 1.0)}, 0.0, kInfinity, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].face, 7);
  EXPECT_DOUBLE_EQ(out[1].t, 1.0);
  EXPECT_DOUBLE_EQ(out[2].t, 3.0);
}

}  // namespace
}  // namespace lucent
