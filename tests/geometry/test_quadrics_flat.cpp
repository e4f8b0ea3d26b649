// Tests for the plane, box and disc: hits and misses, face ids and normals,
// POV-Ray's inside conventions (closed box, half-spaces for plane and disc),
// edges and parallel rays, the disc's hole, clipping, scaled rays, bounds, uv.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"
#include "core/geometry/box.h"
#include "core/geometry/disc.h"
#include "core/geometry/plane.h"

#include "tests/geometry/shape_test_util.h"

namespace lucent {
namespace {

using test::crossings;
using test::expect_vec_near;

// ---- plane ----

TEST(Plane, HitFromEitherSideWithTheSameOutwardNormal) {
  Plane plane(Vec3(0.0, 1.0, 0.0), 2.0);  // y = 2, solid below
  LocalCrossings down = crossings(plane, Vec3(0.5, 5.0, 1.0), Vec3(0.0, -1.5, 0.0));
  ASSERT_EQ(down.size(), 1u);
  EXPECT_DOUBLE_EQ(down[0].t, 2.0);
  LocalCrossings up = crossings(plane, Vec3(0.5, -1.0, 1.0), Vec3(0.3, 0.5, 0.0));
  ASSERT_EQ(up.size(), 1u);
  EXPECT_DOUBLE_EQ(up[0].t, 6.0);
  expect_vec_near(plane.normal(Vec3(0.5, 2.0, 1.0), down[0]), Vec3(0.0, 1.0, 0.0), 0.0);
  expect_vec_near(plane.normal(Vec3(2.3, 2.0, 1.0), up[0]), Vec3(0.0, 1.0, 0.0), 0.0);
}

TEST(Plane, ParallelRaysAndClippingMiss) {
  Plane plane(Vec3(0.0, 0.0, 1.0), -1.0);
  EXPECT_TRUE(crossings(plane, Vec3(0.0, 0.0, 3.0), Vec3(1.0, 1.0, 0.0)).empty());
  EXPECT_TRUE(crossings(plane, Vec3(0.0, 0.0, -1.0), Vec3(1.0, 0.0, 0.0)).empty());
  Vec3 o(0.0, 0.0, 3.0), d(0.0, 0.0, -2.0);
  EXPECT_TRUE(crossings(plane, o, d, 2.0, kInfinity).empty());  // t = 2 itself excluded
  EXPECT_TRUE(crossings(plane, o, d, 0.0, 2.0).empty());
  EXPECT_EQ(crossings(plane, o, d, 1.999, 2.001).size(), 1u);
  EXPECT_TRUE(crossings(plane, o, -d, 0.0, kInfinity).empty());  // pointing away
}

TEST(Plane, NonUnitNormalKeepsTheSurfaceAsGiven) {
  // (0, 2, 0).p = 4 is the plane y = 2.
  Plane plane(Vec3(0.0, 2.0, 0.0), 4.0);
  expect_vec_near(plane.unit_normal(), Vec3(0.0, 1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(plane.distance(), 2.0);
  LocalCrossings hits = crossings(plane, Vec3(0.0), Vec3(0.0, 1.0, 0.0));
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_DOUBLE_EQ(hits[0].t, 2.0);
  Plane tilted(Vec3(1.0, 1.0, 1.0), 3.0);  // x + y + z = 3
  LocalCrossings t = crossings(tilted, Vec3(0.0), Vec3(1.0, 1.0, 1.0));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].t, 1.0, 1e-15);
  EXPECT_NEAR(glm::length(tilted.normal(Vec3(1.0), t[0])), 1.0, 1e-15);
}

TEST(Plane, InsideIsTheHalfSpaceBehindTheNormalSurfaceIncluded) {
  Plane plane(Vec3(1.0, 0.0, 0.0), 1.0);
  EXPECT_TRUE(plane.inside(Vec3(0.0, 100.0, -5.0)));
  EXPECT_TRUE(plane.inside(Vec3(-1e6, 0.0, 0.0)));
  EXPECT_TRUE(plane.inside(Vec3(1.0, 3.0, 0.0)));  // on the plane: POV-Ray counts it inside
  EXPECT_FALSE(plane.inside(Vec3(1.001, 0.0, 0.0)));
  EXPECT_FALSE(plane.bounds().finite());
  EXPECT_EQ(plane.bounds().lo.x, -kInfinity);
  EXPECT_EQ(plane.bounds().hi.z, kInfinity);
  EXPECT_THROW(Plane(Vec3(0.0), 1.0), Error);
}

// ---- box ----

TEST(Box, CornersInAnyOrder) {
  Box box(Vec3(1.0, -1.0, 3.0), Vec3(-2.0, 4.0, 0.0));
  expect_vec_near(box.lo(), Vec3(-2.0, -1.0, 0.0), 0.0);
  expect_vec_near(box.hi(), Vec3(1.0, 4.0, 3.0), 0.0);
  expect_vec_near(box.bounds().lo, box.lo(), 0.0);
  expect_vec_near(box.bounds().hi, box.hi(), 0.0);
}

TEST(Box, EveryFaceHasItsIdAndOutwardNormal) {
  Box box(Vec3(-1.0, -2.0, -3.0), Vec3(1.0, 2.0, 3.0));
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      // A ray from outside the face towards the centre, slightly off-axis.
      Vec3 o(0.1, -0.2, 0.3), d(0.0);
      o[axis] = sign * 10.0;
      d[axis] = -sign * 0.5;
      LocalCrossings hits = crossings(box, o, d);
      ASSERT_EQ(hits.size(), 2u);
      int entry = 2 * axis + (sign > 0 ? 1 : 0), exit = 2 * axis + (sign > 0 ? 0 : 1);
      EXPECT_EQ(hits[0].face, entry);
      EXPECT_EQ(hits[1].face, exit);
      double half = box.hi()[axis];
      EXPECT_DOUBLE_EQ(hits[0].t, (10.0 - half) / 0.5);
      EXPECT_DOUBLE_EQ(hits[1].t, (10.0 + half) / 0.5);
      Vec3 n0 = box.normal(o + hits[0].t * d, hits[0]);
      Vec3 n1 = box.normal(o + hits[1].t * d, hits[1]);
      Vec3 out(0.0);
      out[axis] = sign;
      expect_vec_near(n0, out, 0.0);
      expect_vec_near(n1, -out, 0.0);
      EXPECT_LT(glm::dot(n0, d), 0.0);
      EXPECT_GT(glm::dot(n1, d), 0.0);
    }
  }
}

TEST(Box, ObliqueRayStartsInsideAndClips) {
  Box box(Vec3(0.0), Vec3(2.0, 1.0, 4.0));
  Vec3 o(1.0, 0.5, 2.0), d(0.25, 0.5, -0.25);  // leaves through y = 1 at t = 1
  LocalCrossings ahead = crossings(box, o, d, 1e-9, kInfinity);
  ASSERT_EQ(ahead.size(), 1u);
  EXPECT_DOUBLE_EQ(ahead[0].t, 1.0);
  EXPECT_EQ(ahead[0].face, 3);
  LocalCrossings all = crossings(box, o, d);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_DOUBLE_EQ(all[0].t, -1.0);
  EXPECT_EQ(all[0].face, 2);
  EXPECT_TRUE(crossings(box, o, d, -0.5, 0.5).empty());
  LocalCrossings scaled = crossings(box, o, 8.0 * d, 1e-9, kInfinity);
  ASSERT_EQ(scaled.size(), 1u);
  EXPECT_DOUBLE_EQ(scaled[0].t, 1.0 / 8.0);
}

TEST(Box, MissesEdgesAndParallelRays) {
  Box box(Vec3(-1.0), Vec3(1.0));
  EXPECT_TRUE(crossings(box, Vec3(-3.0, 1.0001, 0.0), Vec3(1.0, 0.0, 0.0)).empty());
  EXPECT_TRUE(crossings(box, Vec3(-3.0, 0.0, 0.0), Vec3(1.0, 2.1, 0.0)).empty());
  EXPECT_TRUE(crossings(box, Vec3(0.0), Vec3(0.0)).empty());
  // Touching the edge x = -1, y = 1 only: one crossing.
  LocalCrossings edge = crossings(box, Vec3(-2.0, 0.0, 0.0), Vec3(1.0, 1.0, 0.0));
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_DOUBLE_EQ(edge[0].t, 1.0);
  // Through the corner (1, 1, 1) and out of the opposite one.
  LocalCrossings diag = crossings(box, Vec3(2.0), Vec3(-1.0));
  ASSERT_EQ(diag.size(), 2u);
  EXPECT_DOUBLE_EQ(diag[0].t, 1.0);
  EXPECT_DOUBLE_EQ(diag[1].t, 3.0);
  // Parallel to x, inside the y and z slabs.
  EXPECT_EQ(crossings(box, Vec3(-5.0, 0.99, -0.99), Vec3(2.0, 0.0, 0.0)).size(), 2u);
}

TEST(Box, FlatBoxIsCrossedOnce) {
  Box flat(Vec3(-1.0, 0.0, -1.0), Vec3(1.0, 0.0, 1.0));
  LocalCrossings hits = crossings(flat, Vec3(0.2, 3.0, 0.1), Vec3(0.0, -1.0, 0.0));
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_DOUBLE_EQ(hits[0].t, 3.0);
}

TEST(Box, InsideIsTheClosedBox) {
  Box box(Vec3(-1.0), Vec3(1.0, 2.0, 3.0));
  EXPECT_TRUE(box.inside(Vec3(0.0)));
  EXPECT_TRUE(box.inside(Vec3(1.0, 2.0, 3.0)));  // a corner counts, as in POV-Ray
  EXPECT_TRUE(box.inside(Vec3(-1.0, 0.0, 0.0)));
  EXPECT_FALSE(box.inside(Vec3(1.0001, 0.0, 0.0)));
  EXPECT_FALSE(box.inside(Vec3(0.0, -1.5, 0.0)));
  EXPECT_FALSE(box.inside(Vec3(0.0, 0.0, 3.1)));
}

TEST(Box, UvUnfoldsTheCubeLikePovRay) {
  Box box(Vec3(0.0), Vec3(2.0));
  auto uv = [&](const Vec3& p, int face) { return box.uv(p, LocalCrossing{0.0, face, 0.0, 0.0}); };
  const double third = 1.0 / 3.0;
  Vec2 pz = uv(Vec3(1.0, 1.0, 2.0), 5);  // +z face centre: second in the middle row
  EXPECT_NEAR(pz.x, 0.375, 1e-15);
  EXPECT_NEAR(pz.y, 0.5, 1e-15);
  Vec2 nx = uv(Vec3(0.0, 1.0, 1.0), 0);
  EXPECT_NEAR(nx.x, 0.125, 1e-15);
  EXPECT_NEAR(nx.y, 0.5, 1e-15);
  EXPECT_NEAR(uv(Vec3(2.0, 1.0, 1.0), 1).x, 0.625, 1e-15);
  EXPECT_NEAR(uv(Vec3(1.0, 1.0, 0.0), 4).x, 0.875, 1e-15);
  EXPECT_NEAR(uv(Vec3(1.0, 2.0, 1.0), 3).y, 1.0 - 0.5 * third, 1e-15);
  EXPECT_NEAR(uv(Vec3(1.0, 0.0, 1.0), 2).y, 0.5 * third, 1e-15);
  // Shared edges meet: +z's right edge (x = 2) is +x's left edge (z = 2).
  EXPECT_NEAR(uv(Vec3(2.0, 0.5, 2.0), 5).x, uv(Vec3(2.0, 0.5, 2.0), 1).x, 1e-15);
  EXPECT_NEAR(uv(Vec3(2.0, 0.5, 2.0), 5).y, uv(Vec3(2.0, 0.5, 2.0), 1).y, 1e-15);
}

// ---- disc ----

TEST(Disc, HitsTheRingAndNotTheHole) {
  Disc disc(Vec3(1.0, 2.0, 3.0), Vec3(0.0, 0.0, 2.0), 2.0, 0.5);
  Vec3 d(0.0, 0.0, -0.25);
  auto at = [&](double x, double y) { return crossings(disc, Vec3(1.0 + x, 2.0 + y, 5.0), d); };
  LocalCrossings ring = at(1.0, 0.0);
  ASSERT_EQ(ring.size(), 1u);
  EXPECT_DOUBLE_EQ(ring[0].t, 8.0);
  EXPECT_EQ(ring[0].face, 0);
  EXPECT_TRUE(at(0.0, 0.0).empty());   // the centre is in the hole
  EXPECT_TRUE(at(0.3, 0.3).empty());   // still in the hole
  EXPECT_EQ(at(0.5, 0.0).size(), 1u);  // the hole's edge belongs to the disc
  EXPECT_EQ(at(0.0, 2.0).size(), 1u);  // and so does the outer edge
  EXPECT_TRUE(at(1.5, 1.5).empty());   // beyond the radius
  Disc full(Vec3(1.0, 2.0, 3.0), Vec3(0.0, 0.0, 1.0), 2.0);
  EXPECT_EQ(crossings(full, Vec3(1.0, 2.0, 5.0), d).size(), 1u);
}

TEST(Disc, NormalInsideParallelAndClipping) {
  Vec3 n = glm::normalize(Vec3(1.0, 1.0, 0.0));
  Disc disc(Vec3(0.0), Vec3(3.0, 3.0, 0.0), 1.0);
  expect_vec_near(disc.unit_normal(), n, 1e-15);
  Vec3 o = -2.0 * n, d = 4.0 * n;
  LocalCrossings hits = crossings(disc, o, d);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].t, 0.5, 1e-15);
  expect_vec_near(disc.normal(Vec3(0.0), hits[0]), n, 1e-15);
  EXPECT_TRUE(crossings(disc, o, d, 0.5 + 1e-12, kInfinity).empty());
  EXPECT_TRUE(crossings(disc, o, Vec3(0.0, 0.0, 1.0)).empty());  // parallel to the disc
  // Inside: the half-space behind the normal, however far from the disc.
  EXPECT_TRUE(disc.inside(-0.1 * n));
  EXPECT_TRUE(disc.inside(Vec3(-100.0, -100.0, 50.0)));
  EXPECT_FALSE(disc.inside(0.1 * n));
  EXPECT_FALSE(disc.inside(Vec3(0.5, -0.5, 0.0)));  // on the plane: not inside
  EXPECT_THROW(Disc(Vec3(0.0), Vec3(0.0), 1.0), Error);
  EXPECT_THROW(Disc(Vec3(0.0), Vec3(1.0), -1.0), Error);
}

TEST(Disc, BoundsContainTheRimAndAreTight) {
  Vec3 c(0.5, -1.0, 2.0), n = glm::normalize(Vec3(1.0, 2.0, -0.5));
  Disc disc(c, n, 1.5, 0.2);
  Bounds b = disc.bounds();
  Vec3 e1 = glm::normalize(glm::cross(n, Vec3(0.0, 0.0, 1.0))), e2 = glm::cross(n, e1);
  Bounds seen;
  for (int j = 0; j < 720; ++j) {
    double phi = radians(0.5 * j);
    Vec3 p = c + 1.5 * (std::cos(phi) * e1 + std::sin(phi) * e2);
    seen.extend(p);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], b.lo[k] - 1e-12);
      EXPECT_LE(p[k], b.hi[k] + 1e-12);
    }
  }
  expect_vec_near(seen.lo, b.lo, 1e-4);
  expect_vec_near(seen.hi, b.hi, 1e-4);
}

}  // namespace
}  // namespace lucent
