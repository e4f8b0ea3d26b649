// Tests for the surfaces of revolution: lathe (every spline kind, against a
// cylinder and a cone of known crossings; horizontal rays; inside) and sor
// (a cylinder profile, caps, open, inside).
#include <gtest/gtest.h>

#include <random>

#include "core/base/error.h"
#include "core/geometry/lathe.h"
#include "shape_test_util.h"

namespace lucent {
namespace {

using test::crossings;

TEST(Lathe, LinearProfileIsACone) {
  // A base disc out to (1, 0), then a cone of slope -1 up to (0, 1).
  Lathe l(SplineKind::Linear, {{0, 0}, {1, 0}, {0, 1}});
  // A ray along x at height 0.5 meets the cone at r = 0.5.
  LocalCrossings c = crossings(l, {-3, 0.5, 0}, {1, 0, 0});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 2.5, 1e-12);
  EXPECT_NEAR(c[1].t, 3.5, 1e-12);
  Vec3 n = l.normal({0.5, 0.5, 0}, c[1]);
  EXPECT_NEAR(std::abs(n.x), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(std::abs(n.y), std::sqrt(0.5), 1e-12);
  // A slanted ray: the crossing lies on the cone r + y = 1.
  c = crossings(l, {-2, 1.5, 0.1}, {1, -0.6, 0.05});
  ASSERT_FALSE(c.empty());
  for (const LocalCrossing& x : c) {
    Vec3 p = Vec3(-2, 1.5, 0.1) + x.t * Vec3(1, -0.6, 0.05);
    double r = std::sqrt(p.x * p.x + p.z * p.z);
    EXPECT_TRUE(std::abs(r + p.y - 1.0) < 1e-10 || std::abs(p.y) < 1e-10) << r << " " << p.y;
  }
  EXPECT_TRUE(l.inside({0.2, 0.3, 0.1}));
  EXPECT_FALSE(l.inside({0.6, 0.6, 0}));
}

TEST(Lathe, EverySplineKindCrossingsAgreeWithInside) {
  std::vector<std::pair<SplineKind, std::vector<Vec2>>> cases = {
      {SplineKind::Quadratic, {{0, -0.5}, {0, 0}, {0.9, 0.6}, {0.3, 1.4}, {0, 2}}},
      {SplineKind::Cubic, {{0, -0.2}, {0, 0}, {0.8, 0.4}, {0.9, 1.2}, {0, 2}, {0, 2.2}}},
      {SplineKind::Bezier,
       {{0, 0}, {1.2, 0}, {0.6, 1.8}, {0, 1.8}, {0, 1.8}, {0, 1.2}, {0, 0.6}, {0, 0}}}};
  unsigned seed = 7;
  for (const auto& [kind, pts] : cases) {
    Lathe l(kind, pts);
    Bounds b = l.bounds();
    std::mt19937 rng(seed++);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int checked = 0;
    for (int r = 0; r < 300; ++r) {
      Vec3 a = b.lo + (b.hi - b.lo) * Vec3(u(rng), u(rng), u(rng));
      Vec3 e = b.lo + (b.hi - b.lo) * Vec3(u(rng), u(rng), u(rng));
      Vec3 o = a - 3.0 * (e - a);
      LocalCrossings c = crossings(l, o, e - a);
      for (size_t i = 0; i < c.size(); ++i) {
        double gb = i ? c[i].t - c[i - 1].t : 1.0,
               ga = i + 1 < c.size() ? c[i + 1].t - c[i].t : 1.0;
        double h = 1e-4 * std::min(gb, ga);
        if (h < 1e-9) continue;
        Ray ray{o, e - a};
        EXPECT_NE(l.inside(ray.at(c[i].t - h)), l.inside(ray.at(c[i].t + h)))
            << "kind " << int(kind) << " o=" << o.x << "," << o.y << "," << o.z
            << " d=" << (e - a).x << "," << (e - a).y << "," << (e - a).z << " i=" << i << " of "
            << c.size() << " t=" << c[i].t;
        ++checked;
      }
    }
    EXPECT_GT(checked, 60);
  }
}

TEST(Lathe, HorizontalRayAndTooFewPoints) {
  // A cylinder of radius 1 from y = 0 to 1 as a quadratic lathe (straight).
  Lathe l(SplineKind::Quadratic, {{1, -1}, {1, 0}, {1, 1}, {1, 2}});
  LocalCrossings c = crossings(l, {0, 0.5, -4}, {0, 0, 1});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 3.0, 1e-12);
  EXPECT_NEAR(c[1].t, 5.0, 1e-12);
  EXPECT_THROW(Lathe(SplineKind::Cubic, {{0, 0}, {1, 1}, {0, 2}}), Error);
  EXPECT_THROW(Lathe(SplineKind::Bezier, {{0, 0}, {1, 1}, {0, 2}, {0, 3}, {1, 1}}), Error);
}

TEST(Sor, CylinderProfileWithCapsAndOpen) {
  // Constant radius 1 between y = 0 and y = 2.
  std::vector<Vec2> pts = {{1, -1}, {1, 0}, {1, 1}, {1, 2}, {1, 3}};
  Sor s(pts, false);
  LocalCrossings c = crossings(s, {0, 0.5, -4}, {0, 0, 1});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 3.0, 1e-12);
  EXPECT_NEAR(c[1].t, 5.0, 1e-12);
  c = crossings(s, {0.3, 5, 0.2}, {0, -1, 0});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0].t, 3.0);
  EXPECT_EQ(c[0].face, 2);
  EXPECT_EQ(c[1].face, 1);
  EXPECT_NEAR(s.normal({0.3, 0, 0.2}, c[1]).y, -1.0, 0.0);
  Vec3 n = s.normal({0, 1, 1}, LocalCrossing{0, 0, 0, 0});
  EXPECT_NEAR(n.z, 1.0, 1e-12);
  EXPECT_TRUE(s.inside({0.5, 1.5, 0.5}));
  EXPECT_FALSE(s.inside({0.8, 1.5, 0.8}));
  EXPECT_FALSE(s.inside({0, 2.1, 0}));
  Sor open(pts, true);
  EXPECT_EQ(crossings(open, {0.3, 5, 0.2}, {0, -1, 0}).size(), 0u);
}

TEST(Sor, VaseRadiusInterpolatesItsPoints) {
  std::vector<Vec2> pts = {{0, -0.2}, {0.6, 0}, {0.4, 0.5}, {0.8, 1.1}, {0.5, 1.6}, {0.6, 2}};
  Sor s(pts, false);
  for (int i = 1; i <= 4; ++i) {
    // A ray towards the axis at a point's height meets the surface at its radius.
    LocalCrossings c = crossings(s, {-3, pts[i].y + (i == 1 ? 1e-9 : 0.0), 0}, {1, 0, 0});
    ASSERT_FALSE(c.empty()) << i;
    EXPECT_NEAR(3.0 - c.front().t, pts[i].x, 1e-7) << i;
  }
  EXPECT_THROW(Sor({{0, 0}, {1, 1}, {1, 2}}, false), Error);
}

}  // namespace
}  // namespace lucent
