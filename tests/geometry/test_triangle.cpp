// Tests for Triangle and SmoothTriangle: hits and barycentrics, both sides,
// edges, parallel and degenerate cases, POV-Ray's normal orientation and
// inside convention, and smooth normal interpolation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/geometry/smooth_triangle.h"
#include "core/geometry/triangle.h"

namespace lucent {
namespace {

void expect_vec(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

LocalCrossings hits(const Shape& s, const Ray& ray, double tmin = 0.0, double tmax = kInfinity) {
  LocalCrossings out;
  s.intersect_all(ray, tmin, tmax, out);
  return out;
}

const Triangle kUnit({0, 0, 0}, {1, 0, 0}, {0, 1, 0});

TEST(Triangle, HitCarriesTAndBarycentrics) {
  auto c = hits(kUnit, {{0.25, 0.125, 5.0}, {0.0, 0.0, -1.0}});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].t, 5.0, 1e-15);
  EXPECT_EQ(c[0].face, 0);
  EXPECT_NEAR(c[0].u, 0.25, 1e-15);   // weight of p1 = (1, 0, 0)
  EXPECT_NEAR(c[0].v, 0.125, 1e-15);  // weight of p2 = (0, 1, 0)
}

TEST(Triangle, BarycentricsReproduceTheHitPointOnAGeneralTriangle) {
  Triangle tri({1.0, -2.0, 0.5}, {3.0, 1.0, -1.0}, {-1.0, 2.0, 2.0});
  Vec3 target = 0.2 * tri.vertex(0) + 0.5 * tri.vertex(1) + 0.3 * tri.vertex(2);
  Vec3 origin(7.0, -3.0, 11.0);
  Ray ray{origin, (target - origin) * 0.37};
  auto c = hits(tri, ray);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].t, 1.0 / 0.37, 1e-12);
  EXPECT_NEAR(c[0].u, 0.5, 1e-12);
  EXPECT_NEAR(c[0].v, 0.3, 1e-12);
  Vec3 p =
      (1.0 - c[0].u - c[0].v) * tri.vertex(0) + c[0].u * tri.vertex(1) + c[0].v * tri.vertex(2);
  expect_vec(p, ray.at(c[0].t), 1e-12);
}

TEST(Triangle, HitFromBothSidesAndMissesOutside) {
  EXPECT_EQ(hits(kUnit, {{0.2, 0.2, -3.0}, {0.0, 0.0, 1.0}}).size(), 1u);
  EXPECT_EQ(hits(kUnit, {{0.2, 0.2, 3.0}, {0.0, 0.0, -1.0}}).size(), 1u);
  EXPECT_TRUE(hits(kUnit, {{0.6, 0.6, 3.0}, {0.0, 0.0, -1.0}}).empty());
  EXPECT_TRUE(hits(kUnit, {{-0.01, 0.5, 3.0}, {0.0, 0.0, -1.0}}).empty());
  EXPECT_TRUE(hits(kUnit, {{0.2, 0.2, 3.0}, {0.0, 0.0, 1.0}}).empty());  // behind
}

TEST(Triangle, EdgesAndVerticesCount) {
  EXPECT_EQ(hits(kUnit, {{0.5, 0.5, 1.0}, {0.0, 0.0, -1.0}}).size(), 1u);  // hypotenuse
  EXPECT_EQ(hits(kUnit, {{0.0, 0.3, 1.0}, {0.0, 0.0, -1.0}}).size(), 1u);  // left edge
  EXPECT_EQ(hits(kUnit, {{1.0, 0.0, 1.0}, {0.0, 0.0, -1.0}}).size(), 1u);  // vertex
}

TEST(Triangle, SharedDiagonalLeaksNoRays) {
  // A unit square as two triangles; every ray through the square hits one.
  Triangle a({0, 0, 0}, {1, 0, 0}, {1, 1, 0});
  Triangle b({0, 0, 0}, {1, 1, 0}, {0, 1, 0});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    double s = u(rng);
    Vec3 target(s, s, 0.0);  // on the shared diagonal
    Vec3 origin(4.0 * u(rng) - 2.0, 4.0 * u(rng) - 2.0, 1.0 + 3.0 * u(rng));
    Ray ray{origin, target - origin};
    size_t n = hits(a, ray).size() + hits(b, ray).size();
    EXPECT_GE(n, 1u) << i;
  }
}

TEST(Triangle, RangeIsStrictAndDirectionScaleSetsT) {
  Ray ray{{0.2, 0.2, 4.0}, {0.0, 0.0, -2.0}};
  auto c = hits(kUnit, ray);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].t, 2.0, 1e-15);
  EXPECT_TRUE(hits(kUnit, ray, 2.0, 10.0).empty());
  EXPECT_TRUE(hits(kUnit, ray, 0.0, 2.0).empty());
  EXPECT_EQ(hits(kUnit, ray, 1.9, 2.1).size(), 1u);
}

TEST(Triangle, RayInThePlaneMisses) {
  EXPECT_TRUE(hits(kUnit, {{-1.0, 0.2, 0.0}, {1.0, 0.0, 0.0}}).empty());
}

TEST(Triangle, NormalHasPovRayOrientationAndNoInside) {
  LocalCrossing c;
  // (p0 - p1) x (p2 - p1) for the unit triangle is -z.
  expect_vec(kUnit.normal({0.2, 0.2, 0.0}, c), {0.0, 0.0, -1.0});
  Triangle flipped({0, 0, 0}, {0, 1, 0}, {1, 0, 0});
  expect_vec(flipped.normal({0.2, 0.2, 0.0}, c), {0.0, 0.0, 1.0});
  EXPECT_FALSE(kUnit.inside({0.2, 0.2, -1.0}));
  EXPECT_FALSE(kUnit.inside({0.2, 0.2, 1.0}));
  EXPECT_FALSE(kUnit.inside({0.2, 0.2, 0.0}));
}

TEST(Triangle, Bounds) {
  Triangle tri({1, -2, 3}, {-4, 5, 0}, {2, 2, -1});
  Bounds b = tri.bounds();
  EXPECT_EQ(b.lo, Vec3(-4, -2, -1));
  EXPECT_EQ(b.hi, Vec3(2, 5, 3));
}

TEST(Triangle, DegenerateTrianglesAreNeverHit) {
  Triangle collinear({0, 0, 0}, {1, 1, 1}, {3, 3, 3});
  Triangle nearly_collinear({0, 0, 0}, {0.1, 0.1, 0.1}, {0.3, 0.3, 0.3});
  Triangle coincident({1, 2, 3}, {1, 2, 3}, {0, 0, 1});
  for (const Triangle* t : {&collinear, &nearly_collinear, &coincident}) {
    EXPECT_TRUE(t->degenerate());
    EXPECT_TRUE(t->bounds().empty());
    EXPECT_TRUE(hits(*t, {{1.0, 1.0, -5.0}, {0.0, 0.0, 1.0}}).empty());
    EXPECT_TRUE(hits(*t, {{0.2, 0.2, -5.0}, {0.0, 0.0, 1.0}}).empty());
  }
  EXPECT_FALSE(kUnit.degenerate());
}

TEST(Triangle, DistantTriangleIsHitAccurately) {
  Vec3 off(1e6, -2e6, 5e5);
  Triangle tri(off + Vec3(0, 0, 0), off + Vec3(2, 0, 0), off + Vec3(0, 2, 1));
  Ray ray{{0.0, 0.0, 0.0}, off + Vec3(0.5, 0.5, 0.25)};
  auto c = hits(tri, ray);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].t, 1.0, 1e-12);
}

const Vec3 kN0 = glm::normalize(Vec3(0.0, 0.0, -1.0));
const Vec3 kN1 = glm::normalize(Vec3(0.6, 0.0, -0.8));
const Vec3 kN2 = glm::normalize(Vec3(0.0, 0.6, -0.8));

TEST(SmoothTriangle, NormalsInterpolateWithBarycentrics) {
  SmoothTriangle tri({0, 0, 0}, kN0, {1, 0, 0}, kN1 * 3.0, {0, 1, 0}, kN2);
  ASSERT_FALSE(tri.degenerate());
  expect_vec(tri.vertex_normal(1), kN1);  // normalised on construction
  LocalCrossing c;
  c.u = 0.0, c.v = 0.0;
  expect_vec(tri.normal({0, 0, 0}, c), kN0);
  c.u = 1.0, c.v = 0.0;
  expect_vec(tri.normal({1, 0, 0}, c), kN1);
  c.u = 0.0, c.v = 1.0;
  expect_vec(tri.normal({0, 1, 0}, c), kN2);

  auto h = hits(tri, {{0.25, 0.5, 2.0}, {0.0, 0.0, -1.0}});
  ASSERT_EQ(h.size(), 1u);
  Vec3 expected = glm::normalize(0.25 * kN0 + 0.25 * kN1 + 0.5 * kN2);
  Vec3 n = tri.normal({0.25, 0.5, 0.0}, h[0]);
  expect_vec(n, expected);
  EXPECT_NEAR(glm::length(n), 1.0, 1e-15);
  // The flat face normal is unchanged.
  expect_vec(tri.face_normal(), {0.0, 0.0, -1.0});
}

TEST(SmoothTriangle, NormalsOnTheOtherSideOfTheFaceAreAccepted) {
  SmoothTriangle tri({0, 0, 0}, -kN0, {1, 0, 0}, -kN1, {0, 1, 0}, -kN2);
  EXPECT_FALSE(tri.degenerate());
  LocalCrossing c;
  c.u = 1.0;
  expect_vec(tri.normal({1, 0, 0}, c), -kN1);
}

TEST(SmoothTriangle, PovRayDegenerateCases) {
  SmoothTriangle zero_normal({0, 0, 0}, kN0, {1, 0, 0}, Vec3(0.0), {0, 1, 0}, kN2);
  SmoothTriangle straddling({0, 0, 0}, kN0, {1, 0, 0}, -kN1, {0, 1, 0}, kN2);
  SmoothTriangle in_plane({0, 0, 0}, kN0, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}, kN2);
  SmoothTriangle flat_points({0, 0, 0}, kN0, {1, 0, 0}, kN1, {2, 0, 0}, kN2);
  for (const SmoothTriangle* t : {&zero_normal, &straddling, &in_plane, &flat_points}) {
    EXPECT_TRUE(t->degenerate());
    EXPECT_TRUE(hits(*t, {{0.2, 0.2, 2.0}, {0.0, 0.0, -1.0}}).empty());
  }
}

}  // namespace
}  // namespace lucent
