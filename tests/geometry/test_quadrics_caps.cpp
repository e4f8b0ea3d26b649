// Tests for the capped and open cylinder and cone: side and cap crossings,
// face ids and normals, rims, tangent rays, inside conventions (POV-Ray's
// solid interior for open ones too), clipping, non-unit directions, bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/base/error.h"
#include "core/geometry/cone.h"
#include "core/geometry/cylinder.h"

#include "tests/geometry/shape_test_util.h"

namespace lucent {
namespace {

using test::crossings;
using test::expect_vec_near;

// ---- cylinder ----

// POV-Ray's default-looking cylinder: along y from 0 to 2, radius 1.
Cylinder y_cylinder(bool open) {
  return Cylinder(Vec3(0.0), Vec3(0.0, 2.0, 0.0), 1.0, open);
}

TEST(Cylinder, SideHitsGiveEnteringAndLeavingWithRadialNormals) {
  Cylinder cyl = y_cylinder(false);
  Vec3 o(-3.0, 1.0, 0.0), d(1.0, 0.0, 0.0);
  LocalCrossings hits = crossings(cyl, o, d);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_DOUBLE_EQ(hits[0].t, 2.0);
  EXPECT_DOUBLE_EQ(hits[1].t, 4.0);
  EXPECT_EQ(hits[0].face, 0);
  EXPECT_EQ(hits[1].face, 0);
  expect_vec_near(cyl.normal(o + hits[0].t * d, hits[0]), Vec3(-1.0, 0.0, 0.0), 1e-15);
  expect_vec_near(cyl.normal(o + hits[1].t * d, hits[1]), Vec3(1.0, 0.0, 0.0), 1e-15);
}

TEST(Cylinder, CapsAlongTheAxisAndOpenCylinderHasNone) {
  Vec3 o(0.3, -1.0, 0.2), d(0.0, 2.0, 0.0);
  LocalCrossings hits = crossings(y_cylinder(false), o, d);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_DOUBLE_EQ(hits[0].t, 0.5);
  EXPECT_DOUBLE_EQ(hits[1].t, 1.5);
  EXPECT_EQ(hits[0].face, 1);
  EXPECT_EQ(hits[1].face, 2);
  Cylinder cyl = y_cylinder(false);
  expect_vec_near(cyl.normal(o + 0.5 * d, hits[0]), Vec3(0.0, -1.0, 0.0), 0.0);
  expect_vec_near(cyl.normal(o + 1.5 * d, hits[1]), Vec3(0.0, 1.0, 0.0), 0.0);
  EXPECT_TRUE(crossings(y_cylinder(true), o, d).empty());
}

TEST(Cylinder, SlantedRayThroughTheTopCapAndTheSide) {
  // From above the top cap, going down and sideways: the cap, then the side.
  Vec3 o(0.0, 3.0, 0.0), d(0.5, -1.0, 0.0);
  LocalCrossings closed = crossings(y_cylinder(false), o, d);
  ASSERT_EQ(closed.size(), 2u);
  EXPECT_EQ(closed[0].face, 2);
  EXPECT_DOUBLE_EQ(closed[0].t, 1.0);
  EXPECT_EQ(closed[1].face, 0);
  EXPECT_DOUBLE_EQ(closed[1].t, 2.0);
  // Open: the ray is already inside the tube's solid after the open end, and
  // only the side crossing remains; its outward normal faces along the ray.
  Cylinder tube = y_cylinder(true);
  LocalCrossings open = crossings(tube, o, d);
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(open[0].face, 0);
  EXPECT_DOUBLE_EQ(open[0].t, 2.0);
  EXPECT_GT(glm::dot(tube.normal(o + 2.0 * d, open[0]), d), 0.0);
}

TEST(Cylinder, RimIsCrossedOnceByTheCap) {
  // Enters exactly through the top rim at (-1, 2, 0) and leaves exactly
  // through the base rim at (1, 0, 0): two crossings, both caps.
  LocalCrossings hits = crossings(y_cylinder(false), Vec3(-2.0, 3.0, 0.0), Vec3(1.0, -1.0, 0.0));
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_DOUBLE_EQ(hits[0].t, 1.0);
  EXPECT_EQ(hits[0].face, 2);
  EXPECT_DOUBLE_EQ(hits[1].t, 3.0);
  EXPECT_EQ(hits[1].face, 1);
  // Open, the same points belong to the side.
  LocalCrossings open = crossings(y_cylinder(true), Vec3(-2.0, 3.0, 0.0), Vec3(1.0, -1.0, 0.0));
  ASSERT_EQ(open.size(), 2u);
  EXPECT_EQ(open[0].face, 0);
  EXPECT_EQ(open[1].face, 0);
}

TEST(Cylinder, TangentRayGivesOneCrossing) {
  // The sphere seed case across the axis of a z cylinder.
  Cylinder cyl(Vec3(0.0, 0.0, -1.0), Vec3(0.0, 0.0, 1.0), 1.0, false);
  Vec3 o(-3.0, 1.0, 0.5), d(0.8, -0.6, 0.0);
  LocalCrossings hits = crossings(cyl, o, d);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].t, 3.0, 1e-12);
  expect_vec_near(o + hits[0].t * d, Vec3(-0.6, -0.8, 0.5), 1e-12);
  // Tangent with a component along the axis too, and a tilted cylinder.
  Vec3 axis = glm::normalize(Vec3(1.0, 2.0, 2.0));
  Vec3 side = glm::normalize(glm::cross(axis, Vec3(0.0, 0.0, 1.0)));
  Vec3 third = glm::cross(axis, side);
  Vec3 base(1.0, -2.0, 0.5);
  Cylinder tilted(base, base + 4.0 * axis, 0.5, true);
  Vec3 touch = base + 2.0 * axis + 0.5 * side;
  Vec3 dir = 3.0 * (third + 0.25 * axis);
  LocalCrossings t = crossings(tilted, touch - 1.5 * dir, dir);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].t, 1.5, 1e-7);  // a double root is only good to sqrt(eps)
}

TEST(Cylinder, InsideIsTheSolidForCappedAndOpenAlike) {
  for (bool open : {false, true}) {
    Cylinder cyl = y_cylinder(open);
    EXPECT_TRUE(cyl.inside(Vec3(0.0, 1.0, 0.0)));
    EXPECT_TRUE(cyl.inside(Vec3(0.7, 0.1, -0.7)));
    EXPECT_FALSE(cyl.inside(Vec3(0.8, 1.0, 0.8)));
    EXPECT_FALSE(cyl.inside(Vec3(0.0, 2.1, 0.0)));
    EXPECT_FALSE(cyl.inside(Vec3(0.0, -0.1, 0.0)));
  }
  // On the surface: POV-Ray's tolerance is inward when capped, outward when open.
  EXPECT_FALSE(y_cylinder(false).inside(Vec3(1.0, 1.0, 0.0)));
  EXPECT_TRUE(y_cylinder(true).inside(Vec3(1.0, 1.0, 0.0)));
  EXPECT_FALSE(y_cylinder(false).inside(Vec3(0.0, 2.0, 0.0)));
  EXPECT_TRUE(y_cylinder(true).inside(Vec3(0.0, 2.0, 0.0)));
}

TEST(Cylinder, StartingInsideClippingAndScaledDirections) {
  Cylinder cyl = y_cylinder(false);
  Vec3 o(0.0, 1.0, 0.0), d = glm::normalize(Vec3(0.3, 1.0, -0.2));
  LocalCrossings ahead = crossings(cyl, o, d, 1e-9, kInfinity);
  ASSERT_EQ(ahead.size(), 1u);
  EXPECT_EQ(ahead[0].face, 2);
  EXPECT_NEAR((o + ahead[0].t * d).y, 2.0, 1e-14);
  LocalCrossings all = crossings(cyl, o, d);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].face, 1);
  EXPECT_TRUE(crossings(cyl, o, d, 1e-9, 0.9 * ahead[0].t).empty());
  for (double k : {0.001, 0.5, 40.0}) {
    LocalCrossings s = crossings(cyl, o, k * d);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_NEAR(s[0].t, all[0].t / k, 1e-12 * std::abs(all[0].t) / k);
    EXPECT_NEAR(s[1].t, all[1].t / k, 1e-12 * std::abs(all[1].t) / k);
  }
}

TEST(Cylinder, MissesAndAxisParallelRays) {
  Cylinder cyl = y_cylinder(false);
  EXPECT_TRUE(crossings(cyl, Vec3(-3.0, 1.0, 1.0001), Vec3(1.0, 0.0, 0.0)).empty());
  EXPECT_TRUE(crossings(cyl, Vec3(-3.0, 2.5, 0.0), Vec3(1.0, 0.0, 0.0)).empty());
  EXPECT_TRUE(crossings(cyl, Vec3(1.5, -1.0, 0.0), Vec3(0.0, 1.0, 0.0)).empty());
  EXPECT_TRUE(crossings(cyl, Vec3(0.0, 1.0, 0.0), Vec3(0.0)).empty());
}

TEST(Cylinder, DegenerateInputsAreRejected) {
  EXPECT_THROW(Cylinder(Vec3(1.0), Vec3(1.0), 1.0, false), Error);
  EXPECT_THROW(Cylinder(Vec3(0.0), Vec3(1.0), -1.0, false), Error);
}

// ---- cone ----

// A pointed cone: radius 1 at the origin, apex at y = 1.
Cone pointed_cone(bool open) {
  return Cone(Vec3(0.0), 1.0, Vec3(0.0, 1.0, 0.0), 0.0, open);
}

TEST(Cone, SideNormalTiltsWithTheSlope) {
  Cone cone = pointed_cone(false);
  Vec3 o(-3.0, 0.5, 0.0), d(1.0, 0.0, 0.0);
  LocalCrossings hits = crossings(cone, o, d);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_DOUBLE_EQ(hits[0].t, 2.5);
  EXPECT_DOUBLE_EQ(hits[1].t, 3.5);
  double s = std::sqrt(0.5);
  expect_vec_near(cone.normal(o + hits[0].t * d, hits[0]), Vec3(-s, s, 0.0), 1e-15);
  expect_vec_near(cone.normal(o + hits[1].t * d, hits[1]), Vec3(s, s, 0.0), 1e-15);
  // At the apex the normal points along the axis, away from the base.
  expect_vec_near(cone.normal(Vec3(0.0, 1.0, 0.0), hits[0]), Vec3(0.0, 1.0, 0.0), 0.0);
}

TEST(Cone, AxisRayHitsTheApexAndTheBaseCap) {
  Cone cone = pointed_cone(false);
  LocalCrossings hits = crossings(cone, Vec3(0.0, 4.0, 0.0), Vec3(0.0, -1.0, 0.0));
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].t, 3.0, 1e-12);
  EXPECT_EQ(hits[0].face, 0);  // the apex has no cap
  EXPECT_DOUBLE_EQ(hits[1].t, 4.0);
  EXPECT_EQ(hits[1].face, 1);
  expect_vec_near(cone.normal(Vec3(0.0), hits[1]), Vec3(0.0, -1.0, 0.0), 0.0);
  LocalCrossings open = crossings(pointed_cone(true), Vec3(0.0, 4.0, 0.0), Vec3(0.0, -1.0, 0.0));
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(open[0].face, 0);
}

TEST(Cone, FrustumCapsKeepTheirEndsAsGiven) {
  // Wider at the cap end than at the base: POV-Ray would swap the ends, the
  // face ids here still follow the arguments.
  Cone cone(Vec3(0.0, 0.0, 0.0), 0.5, Vec3(0.0, 0.0, 2.0), 1.5, false);
  Vec3 o(0.1, 0.0, -1.0), d(0.0, 0.0, 1.0);
  LocalCrossings hits = crossings(cone, o, d);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_EQ(hits[0].face, 1);
  EXPECT_DOUBLE_EQ(hits[0].t, 1.0);
  EXPECT_EQ(hits[1].face, 2);
  EXPECT_DOUBLE_EQ(hits[1].t, 3.0);
  expect_vec_near(cone.normal(o + d, hits[0]), Vec3(0.0, 0.0, -1.0), 0.0);
  expect_vec_near(cone.normal(o + 3.0 * d, hits[1]), Vec3(0.0, 0.0, 1.0), 0.0);
  // Outside the small base but inside the wide cap: through the side, then the cap.
  LocalCrossings side = crossings(cone, Vec3(1.0, 0.0, -1.0), d);
  ASSERT_EQ(side.size(), 2u);
  EXPECT_EQ(side[0].face, 0);
  EXPECT_DOUBLE_EQ(side[0].t, 1.0 + 0.5 / 0.5);  // radius 1 at z = 1
  EXPECT_EQ(side[1].face, 2);
  Vec3 n = cone.normal(Vec3(1.0, 0.0, 1.0), side[0]);
  expect_vec_near(n, glm::normalize(Vec3(1.0, 0.0, -0.5)), 1e-15);
  EXPECT_TRUE(crossings(Cone(Vec3(0.0), 0.5, Vec3(0.0, 0.0, 2.0), 1.5, true), o, d).empty());
}

TEST(Cone, TangentRaysGiveOneCrossing) {
  // radius(y) = 1 - y / 2: at y = 0.5 the surface point (0.75, 0.5, 0).
  Cone cone(Vec3(0.0), 1.0, Vec3(0.0, 1.0, 0.0), 0.5, false);
  Vec3 p(0.75, 0.5, 0.0);
  LocalCrossings around = crossings(cone, p - 3.0 * Vec3(0.0, 0.0, 1.0), Vec3(0.0, 0.0, 1.0));
  ASSERT_EQ(around.size(), 1u);
  EXPECT_NEAR(around[0].t, 3.0, 1e-12);
  // In the tangent plane, also climbing: the tangent plane holds (0, 0, 1)
  // and the generating line's direction (-0.5, 1, 0).
  Vec3 dir = 2.0 * (Vec3(0.0, 0.0, 1.0) + 0.3 * Vec3(-0.5, 1.0, 0.0));
  LocalCrossings climb = crossings(cone, p - 1.25 * dir, dir);
  ASSERT_EQ(climb.size(), 1u);
  EXPECT_NEAR(climb[0].t, 1.25, 1e-7);
  // Moved off the surface a little, the same ray misses or crosses twice.
  EXPECT_TRUE(
      crossings(cone, p + Vec3(1e-6, 0.0, 0.0) - 3.0 * Vec3(0, 0, 1), Vec3(0, 0, 1)).empty());
  EXPECT_EQ(crossings(cone, p - Vec3(1e-6, 0.0, 0.0) - 3.0 * Vec3(0, 0, 1), Vec3(0, 0, 1)).size(),
            2u);
}

TEST(CapsTangent, TangentRaysInArbitraryOrientationsGiveOneCrossing) {
  // A surface point of a tilted side, and a ray in its tangent plane that is
  // not along the generating line: rounding makes the discriminant a tiny
  // number of either sign, which must still count as a double root.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.1, 0.9);
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    Vec3 base(3.0 * u(rng), 3.0 * u(rng), 3.0 * u(rng));
    Vec3 w = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
    double len = 1.0 + 2.0 * pos(rng), r0 = 0.2 + pos(rng), r1 = i % 2 ? r0 : 0.2 * pos(rng);
    Vec3 e1 = glm::normalize(glm::cross(w, Vec3(0.3, 0.5, 0.8))), e2 = glm::cross(w, e1);
    double phi = 6.0 * u(rng), z = len * pos(rng), k = (r1 - r0) / len;
    Vec3 radial = std::cos(phi) * e1 + std::sin(phi) * e2;
    Vec3 around = -std::sin(phi) * e1 + std::cos(phi) * e2;
    Vec3 p = base + z * w + (r0 + k * z) * radial;
    Vec3 dir = (3.0 + 2.0 * u(rng)) * (around + 0.5 * u(rng) * (w + k * radial));
    double tau = 2.0 + u(rng);
    LocalCrossings hits;
    if (i % 2) {
      Cylinder(base, base + len * w, r0, true)
          .intersect_all(Ray{p - tau * dir, dir}, -kInfinity, kInfinity, hits);
    } else {
      Cone(base, r0, base + len * w, r1, true)
          .intersect_all(Ray{p - tau * dir, dir}, -kInfinity, kInfinity, hits);
    }
    ASSERT_EQ(hits.size(), 1u) << "case " << i;
    EXPECT_NEAR(hits[0].t, tau, 1e-6);
    ++checked;
  }
  EXPECT_EQ(checked, 500);
}

TEST(Cone, InsideIsTheSolidFrustum) {
  for (bool open : {false, true}) {
    Cone cone = pointed_cone(open);
    EXPECT_TRUE(cone.inside(Vec3(0.0, 0.5, 0.0)));
    EXPECT_TRUE(cone.inside(Vec3(0.45, 0.5, 0.0)));
    EXPECT_FALSE(cone.inside(Vec3(0.55, 0.5, 0.0)));
    EXPECT_FALSE(cone.inside(Vec3(0.0, 1.2, 0.0)));   // beyond the apex: not the mirrored nappe
    EXPECT_FALSE(cone.inside(Vec3(0.0, -0.1, 0.0)));  // below the base
    EXPECT_FALSE(cone.inside(Vec3(0.0, -1.0, 0.0)));
  }
  EXPECT_FALSE(pointed_cone(false).inside(Vec3(0.0, 0.0, 0.5)));  // on the base cap
  EXPECT_TRUE(pointed_cone(true).inside(Vec3(0.0, 0.0, 0.5)));
}

TEST(Cone, EqualRadiiMatchTheCylinder) {
  Vec3 base(0.5, -1.0, 2.0), cap(-1.0, 2.0, 1.0);
  for (bool open : {false, true}) {
    Cone cone(base, 0.8, cap, 0.8, open);
    Cylinder cyl(base, cap, 0.8, open);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    int total = 0;
    for (int i = 0; i < 2000; ++i) {
      Vec3 o(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
      LocalCrossings a = crossings(cone, o, d), b = crossings(cyl, o, d);
      ASSERT_EQ(a.size(), b.size());
      for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_NEAR(a[k].t, b[k].t, 1e-9 * std::max(1.0, std::abs(b[k].t)));
        EXPECT_EQ(a[k].face, b[k].face);
        expect_vec_near(cone.normal(o + a[k].t * d, a[k]), cyl.normal(o + b[k].t * d, b[k]), 1e-9);
      }
      total += static_cast<int>(a.size());
    }
    EXPECT_GT(total, 400);  // the rays do hit
  }
}

TEST(Cone, DegenerateInputsAreRejected) {
  EXPECT_THROW(Cone(Vec3(0.0), 1.0, Vec3(0.0), 0.5, false), Error);
  EXPECT_THROW(Cone(Vec3(0.0), -1.0, Vec3(1.0), 0.5, false), Error);
  Cone line(Vec3(0.0), 0.0, Vec3(0.0, 1.0, 0.0), 0.0, false);
  EXPECT_TRUE(crossings(line, Vec3(-1.0, 0.5, 0.0), Vec3(1.0, 0.0, 0.0)).empty());
}

// ---- bounds ----

TEST(CapsBounds, ContainSampledSurfacePointsAndAreTight) {
  Vec3 base(1.0, -2.0, 0.5), cap(-1.5, 1.0, 3.0);
  Cylinder cyl(base, cap, 0.7, false);
  Cone cone(base, 1.2, cap, 0.3, false);
  Vec3 w = glm::normalize(cap - base);
  Vec3 e1 = glm::normalize(glm::cross(w, Vec3(0.0, 0.0, 1.0))), e2 = glm::cross(w, e1);
  for (int which = 0; which < 2; ++which) {
    Bounds b = which == 0 ? cyl.bounds() : cone.bounds();
    Bounds seen;
    for (int i = 0; i <= 64; ++i) {
      for (int j = 0; j < 360; ++j) {
        double s = i / 64.0, phi = radians(j);
        double r = which == 0 ? 0.7 : 1.2 + (0.3 - 1.2) * s;
        Vec3 p = base + s * (cap - base) + r * (std::cos(phi) * e1 + std::sin(phi) * e2);
        seen.extend(p);
        for (int k = 0; k < 3; ++k) {
          EXPECT_GE(p[k], b.lo[k] - 1e-12);
          EXPECT_LE(p[k], b.hi[k] + 1e-12);
        }
      }
    }
    expect_vec_near(seen.lo, b.lo, 1e-3);  // tight: the rims reach every side
    expect_vec_near(seen.hi, b.hi, 1e-3);
  }
}

}  // namespace
}  // namespace lucent
