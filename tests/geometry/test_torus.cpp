// Tests for Torus: crossings against analytic answers (axis rays, tangent
// rays, distant origins, unnormalised directions), random rays checked against
// the implicit surface and inside(), normals, inside, bounds and uv.
#include "core/geometry/torus.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace lucent {
namespace {

constexpr double kR = 2.0;
constexpr double kr = 0.5;

LocalCrossings hits(const Torus& torus, const Ray& ray, double tmin = 0.0,
                    double tmax = kInfinity) {
  LocalCrossings out;
  torus.intersect_all(ray, tmin, tmax, out);
  return out;
}

// Signed distance to the tube surface: negative inside.
double tube_distance(const Vec3& p, double major, double minor) {
  double rho = std::sqrt(p.x * p.x + p.z * p.z);
  return std::sqrt((rho - major) * (rho - major) + p.y * p.y) - minor;
}

TEST(Torus, RayAlongXAxisCrossesFourTimesAtPlusMinusRPlusMinusr) {
  Torus torus(kR, kr);
  auto c = hits(torus, {{-10.0, 0.0, 0.0}, {1.0, 0.0, 0.0}});
  ASSERT_EQ(c.size(), 4u);
  const double expected_x[4] = {-(kR + kr), -(kR - kr), kR - kr, kR + kr};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(c[i].t, 10.0 + expected_x[i], 1e-12) << i;
    EXPECT_EQ(c[i].face, 0);
  }
}

TEST(Torus, TIsTheParameterOfTheGivenUnnormalisedDirection) {
  Torus torus(kR, kr);
  auto c = hits(torus, {{0.0, 0.0, -10.0}, {0.0, 0.0, 4.0}});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c[0].t, (10.0 - 2.5) / 4.0, 1e-12);
  EXPECT_NEAR(c[1].t, (10.0 - 1.5) / 4.0, 1e-12);
  EXPECT_NEAR(c[2].t, (10.0 + 1.5) / 4.0, 1e-12);
  EXPECT_NEAR(c[3].t, (10.0 + 2.5) / 4.0, 1e-12);
}

TEST(Torus, VerticalRaysThroughTheTubeAndThroughTheHole) {
  Torus torus(kR, kr);
  auto c = hits(torus, {{kR, 10.0, 0.0}, {0.0, -1.0, 0.0}});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 10.0 - kr, 1e-12);
  EXPECT_NEAR(c[1].t, 10.0 + kr, 1e-12);
  EXPECT_TRUE(hits(torus, {{0.0, 10.0, 0.0}, {0.0, -1.0, 0.0}}).empty());
  EXPECT_TRUE(hits(torus, {{0.0, 10.0, 0.3}, {0.0, -1.0, 0.0}}).empty());
}

TEST(Torus, RangeLimitsAreStrict) {
  Torus torus(kR, kr);
  Ray ray{{-10.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  auto c = hits(torus, ray, 8.0, 12.0);  // only the two inner crossings
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 10.0 - 1.5, 1e-12);
  EXPECT_NEAR(c[1].t, 10.0 + 1.5, 1e-12);
  // Origin inside the tube: the crossing behind is excluded.
  c = hits(torus, {{kR, 0.0, 0.0}, {1.0, 0.0, 0.0}}, 1e-9);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].t, kr, 1e-12);
  EXPECT_TRUE(hits(torus, ray, 0.0, 7.0).empty());
}

TEST(Torus, RaysLeavingTheSurfaceDoNotHitItAgain) {
  Torus torus(kR, kr);
  Vec3 dir = glm::normalize(Vec3(1.0, 0.02, 0.01));
  Ray ray{Vec3(-6.0, -0.05, -0.1), dir};
  auto c = hits(torus, ray);
  ASSERT_EQ(c.size(), 4u);
  for (size_t i = 0; i < c.size(); ++i) {
    // Continue from each crossing with a small tmin: only the later ones remain.
    Ray next{ray.at(c[i].t), dir * 3.0};
    auto rest = hits(torus, next, 1e-9);
    ASSERT_EQ(rest.size(), 3 - i) << i;
    for (size_t k = 0; k < rest.size(); ++k) {
      EXPECT_NEAR(rest[k].t * 3.0, c[i + 1 + k].t - c[i].t, 1e-9);
    }
  }
}

TEST(Torus, RayTangentToTheTopGivesOneCrossingPerTouch) {
  Torus torus(kR, kr);
  // The line y = r, z = 0 touches the top circle at x = -R and x = +R.
  auto c = hits(torus, {{-10.0, kr, 0.0}, {1.0, 0.0, 0.0}});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 10.0 - kR, 1e-6);
  EXPECT_NEAR(c[1].t, 10.0 + kR, 1e-6);
  // Touching the outer equator, which is also on the bounding sphere: one.
  c = hits(torus, {{-10.0, 0.0, kR + kr}, {1.0, 0.0, 0.0}});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].t, 10.0, 1e-6);
  // Clearly above the top: nothing.
  EXPECT_TRUE(hits(torus, {{-10.0, kr + 1e-4, 0.0}, {1.0, 0.0, 0.0}}).empty());
}

TEST(Torus, DistantOriginKeepsAbsoluteAccuracy) {
  Torus torus(kR, kr);
  const double y = 0.1, z = 0.2, far = 1e6;
  auto c = hits(torus, {{-far, y, z}, {1.0, 0.0, 0.0}});
  ASSERT_EQ(c.size(), 4u);
  double w = std::sqrt(kr * kr - y * y);
  double xin = std::sqrt((kR - w) * (kR - w) - z * z);
  double xout = std::sqrt((kR + w) * (kR + w) - z * z);
  const double expected_x[4] = {-xout, -xin, xin, xout};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(c[i].t, far + expected_x[i], 1e-8) << i;
}

TEST(Torus, RandomRaysLandOnTheSurfaceAndAlternateInsideOutside) {
  Torus torus(1.5, 0.4);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int total = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Vec3 origin(5.0 * u(rng), 5.0 * u(rng), 5.0 * u(rng));
    Vec3 target(1.9 * u(rng), 0.4 * u(rng), 1.9 * u(rng));
    double scale = 0.01 + 10.0 * (0.5 + 0.5 * u(rng));
    Ray ray{origin, (target - origin) * scale};
    auto c = hits(torus, ray, 0.0);
    ASSERT_LE(c.size(), 4u);
    for (size_t i = 0; i < c.size(); ++i) {
      EXPECT_NEAR(tube_distance(ray.at(c[i].t), 1.5, 0.4), 0.0, 1e-9) << trial;
      if (i > 0) {
        EXPECT_LT(c[i - 1].t, c[i].t);
      }
    }
    // Between consecutive crossings the ray alternates inside/outside,
    // starting from the origin's state (skip rare near-tangent pieces).
    bool state = torus.inside(ray.origin);
    for (size_t i = 0; i < c.size(); ++i) {
      double next = i + 1 < c.size() ? c[i + 1].t : c[i].t + 1.0;
      Vec3 m = ray.at(0.5 * (c[i].t + next));
      if (std::abs(tube_distance(m, 1.5, 0.4)) < 1e-6) break;
      EXPECT_NE(torus.inside(m), state) << trial << " crossing " << i;
      state = torus.inside(m);
    }
    // Dense sampling finds no sign change that the solver missed.
    int changes = 0;
    bool prev = torus.inside(ray.origin);
    for (int k = 1; k <= 4000; ++k) {
      bool now = torus.inside(ray.at(k * (1.0 / 4000.0) * 2.0));
      if (now != prev) ++changes;
      prev = now;
    }
    int in_range = 0;
    for (auto& x : c) {
      if (x.t <= 2.0) ++in_range;
    }
    EXPECT_LE(changes, in_range) << trial;
    total += static_cast<int>(c.size());
  }
  EXPECT_GT(total, 3000);  // most rays aimed at the bounds do hit
}

TEST(Torus, OutwardUnitNormals) {
  Torus torus(kR, kr);
  LocalCrossing c;
  auto expect_vec = [](const Vec3& a, const Vec3& b) {
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(a.y, b.y, 1e-12);
    EXPECT_NEAR(a.z, b.z, 1e-12);
  };
  expect_vec(torus.normal({kR + kr, 0, 0}, c), {1, 0, 0});
  expect_vec(torus.normal({kR - kr, 0, 0}, c), {-1, 0, 0});
  expect_vec(torus.normal({0, kr, kR}, c), {0, 1, 0});
  expect_vec(torus.normal({0, -kr, -kR}, c), {0, -1, 0});
  double theta = 0.7, phi = 2.1;  // tube angle, angle around y
  Vec3 p((kR + kr * std::cos(theta)) * std::cos(phi), kr * std::sin(theta),
         (kR + kr * std::cos(theta)) * std::sin(phi));
  expect_vec(torus.normal(p, c),
             {std::cos(theta) * std::cos(phi), std::sin(theta), std::cos(theta) * std::sin(phi)});
}

TEST(Torus, InsideFollowsPovRayClosedTube) {
  Torus torus(kR, kr);
  EXPECT_TRUE(torus.inside({kR, 0, 0}));
  EXPECT_TRUE(torus.inside({0, 0.2, -kR}));
  EXPECT_TRUE(torus.inside({kR + kr, 0, 0}));  // the surface counts as inside
  EXPECT_FALSE(torus.inside({kR + kr + 1e-9, 0, 0}));
  EXPECT_FALSE(torus.inside({0, 0, 0}));  // the hole
  EXPECT_FALSE(torus.inside({kR, kr + 1e-9, 0}));
}

TEST(Torus, BoundsAndUv) {
  Torus torus(kR, kr);
  Bounds b = torus.bounds();
  EXPECT_EQ(b.lo, Vec3(-2.5, -0.5, -2.5));
  EXPECT_EQ(b.hi, Vec3(2.5, 0.5, 2.5));
  LocalCrossing c;
  Vec2 uv = torus.uv({kR + kr, 0, 0}, c);  // +x, outer equator
  EXPECT_NEAR(uv.x, 0.5, 1e-12);
  EXPECT_NEAR(uv.y, 0.5, 1e-12);
  uv = torus.uv({0, kr, kR}, c);  // +z, top of the tube
  EXPECT_NEAR(uv.x, 0.25, 1e-12);
  EXPECT_NEAR(uv.y, 0.75, 1e-12);
  uv = torus.uv({0, -kr, -kR}, c);  // -z, bottom
  EXPECT_NEAR(uv.x, 0.75, 1e-12);
  EXPECT_NEAR(uv.y, 0.25, 1e-12);
}

TEST(Torus, DegenerateTorusIsNeverHit) {
  for (Torus torus : {Torus(2.0, 0.0), Torus(0.0, 1.0), Torus(-1.0, 0.5)}) {
    EXPECT_TRUE(hits(torus, {{-10.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}).empty());
    EXPECT_FALSE(torus.inside({0, 0, 0}));
    EXPECT_TRUE(torus.bounds().empty());
  }
}

TEST(Torus, SpindleTorusWithMinorAboveMajorIsHit) {
  Torus torus(0.5, 1.0);  // self-intersecting: the tube covers the axis
  EXPECT_TRUE(torus.inside({0, 0, 0}));
  auto c = hits(torus, {{0.0, 10.0, 0.0}, {0.0, -1.0, 0.0}});
  ASSERT_FALSE(c.empty());
  // The outer surface along the axis: y^2 + 0.25 = 1.
  EXPECT_NEAR(c.front().t, 10.0 - std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(c.back().t, 10.0 + std::sqrt(0.75), 1e-12);
}

}  // namespace
}  // namespace lucent
