// Tests for the flat and swept shapes: polygon (sub-polygons, even-odd,
// degenerate input), the spline segments, and prism (linear and conic
// sweeps, caps, open, inside, normals, agreement of crossings with inside()).
#include <gtest/gtest.h>

#include <random>

#include "core/base/error.h"
#include "core/geometry/polygon.h"
#include "core/geometry/prism.h"
#include "core/geometry/spline2d.h"
#include "shape_test_util.h"

namespace lucent {
namespace {

using test::crossings;
using test::expect_vec_near;

// For random rays through the box, inside() flips across every crossing of a
// closed solid (tested a little before and after it).
void expect_crossings_flip_inside(const Shape& s, const Bounds& box, unsigned seed,
                                  int rays = 400) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int r = 0; r < rays; ++r) {
    Vec3 a = box.lo + (box.hi - box.lo) * Vec3(u(rng), u(rng), u(rng));
    Vec3 b = box.lo + (box.hi - box.lo) * Vec3(u(rng), u(rng), u(rng));
    Vec3 o = a - 3.0 * (b - a);
    LocalCrossings c = crossings(s, o, b - a);
    for (size_t i = 0; i < c.size(); ++i) {
      double gap_before = i ? c[i].t - c[i - 1].t : 1.0;
      double gap_after = i + 1 < c.size() ? c[i + 1].t - c[i].t : 1.0;
      double h = 1e-4 * std::min(gap_before, gap_after);
      if (h < 1e-9) continue;  // grazing or a corner: nothing to learn
      Ray ray{o, b - a};
      EXPECT_NE(s.inside(ray.at(c[i].t - h)), s.inside(ray.at(c[i].t + h)))
          << "ray " << r << " crossing " << i << " at t=" << c[i].t;
      ++checked;
    }
  }
  EXPECT_GT(checked, rays / 4);
}

TEST(Polygon, SquareWithHoleAndIslandByEvenOdd) {
  // Outer square, inner hole, island in the hole; each closed by its first point.
  std::vector<Vec3> pts = {{-2, -2, 0},   {2, -2, 0},     {2, 2, 0},       {-2, 2, 0},
                           {-2, -2, 0},   {-1, -1, 0},    {1, -1, 0},      {1, 1, 0},
                           {-1, 1, 0},    {-1, -1, 0},    {-0.5, -0.5, 0}, {0.5, -0.5, 0},
                           {0.5, 0.5, 0}, {-0.5, 0.5, 0}, {-0.5, -0.5, 0}};
  Polygon p(pts);
  ASSERT_FALSE(p.degenerate());
  auto hit_at = [&](double x, double y) { return crossings(p, {x, y, -5}, {0, 0, 1}).size(); };
  EXPECT_EQ(hit_at(1.5, 0.0), 1u);   // the frame
  EXPECT_EQ(hit_at(0.75, 0.0), 0u);  // the hole
  EXPECT_EQ(hit_at(0.0, 0.0), 1u);   // the island
  EXPECT_EQ(hit_at(3.0, 0.0), 0u);   // outside
  LocalCrossings c = crossings(p, {1.5, 0.0, -5}, {0, 0, 2});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].t, 2.5);
  Vec3 n = p.normal({1.5, 0, 0}, c[0]);
  EXPECT_NEAR(std::abs(n.z), 1.0, 1e-15);
  EXPECT_FALSE(p.inside({0, 0, 0}));                         // POV-Ray: no inside
  EXPECT_EQ(crossings(p, {0, 0, 0}, {1, 0, 0}).size(), 0u);  // in its plane
}

TEST(Polygon, TiltedPlaneAndDegenerateInput) {
  std::vector<Vec3> tri = {{0, 0, 0}, {1, 1, 0}, {0, 1, 1}, {0, 0, 0}};
  Polygon p(tri);
  ASSERT_FALSE(p.degenerate());
  Vec3 centre = (tri[0] + tri[1] + tri[2]) / 3.0;
  Vec3 n = glm::normalize(glm::cross(tri[1] - tri[0], tri[2] - tri[0]));
  LocalCrossings c = crossings(p, centre - 2.0 * n, n);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].t, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(glm::dot(p.normal(centre, c[0]), n)), 1.0, 1e-12);
  Polygon collinear({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 0}});
  EXPECT_TRUE(collinear.degenerate());
  EXPECT_TRUE(collinear.bounds().empty());
  Polygon skew({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.5}, {0, 0, 0}});
  EXPECT_TRUE(skew.degenerate());  // not coplanar: POV-Ray ignores it
  EXPECT_EQ(crossings(skew, {0.5, 0.5, -1}, {0, 0, 1}).size(), 0u);
}

TEST(Spline2d, SegmentsInterpolateTheirPoints) {
  std::vector<Vec2> cubic = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 0}, {0, 1}};
  auto segs = prism_segments(SplineKind::Cubic, cubic);
  ASSERT_EQ(segs.size(), 4u);  // closes on the second point; the last two are controls
  expect_vec_near(Vec3(segs[0].at(0.0), 0), Vec3(1, 0, 0), 1e-15);
  expect_vec_near(Vec3(segs[0].at(1.0), 0), Vec3(0, 1, 0), 1e-15);
  // A Bezier piece of a prism runs from its last point to its first.
  std::vector<Vec2> bez = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CubicSegment2 g = make_segment(SplineKind::Bezier, bez.data(), true);
  expect_vec_near(Vec3(g.at(0.0), 0), Vec3(0, 1, 0), 1e-15);
  expect_vec_near(Vec3(g.at(1.0), 0), Vec3(0, 0, 0), 1e-15);
  EXPECT_THROW(prism_segments(SplineKind::Quadratic, {{0, 0}, {1, 0}}), Error);
  // Crossing count of the unit diamond outline.
  std::vector<Vec2> diamond = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 0}};
  auto d = prism_segments(SplineKind::Linear, diamond);
  EXPECT_EQ(count_crossings(d, {0.1, 0.05}) & 1, 1);
  EXPECT_EQ(count_crossings(d, {0.9, 0.5}) & 1, 0);
}

TEST(Prism, LinearSweepSquareCapsSidesAndInside) {
  std::vector<Vec2> sq = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
  Prism p(SplineKind::Linear, false, 2.0, -1.0, sq, false);  // heights swapped
  Bounds b = p.bounds();
  expect_vec_near(b.lo, {-1, -1, -1}, 0.0);
  expect_vec_near(b.hi, {1, 2, 1}, 0.0);
  LocalCrossings c = crossings(p, {0.2, 5, 0.3}, {0, -1, 0});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0].t, 3.0);
  EXPECT_EQ(c[0].face, 2);
  EXPECT_DOUBLE_EQ(c[1].t, 6.0);
  EXPECT_EQ(c[1].face, 1);
  c = crossings(p, {-5, 0.5, 0.25}, {1, 0, 0});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 4.0, 1e-14);
  EXPECT_NEAR(c[1].t, 6.0, 1e-14);
  expect_vec_near(glm::abs(p.normal({-1, 0.5, 0.25}, c[0])), {1, 0, 0}, 1e-15);
  EXPECT_TRUE(p.inside({0, 0, 0}));
  EXPECT_TRUE(p.inside({0, -1, 0}));  // h1 <= y
  EXPECT_FALSE(p.inside({0, 2, 0}));  // y < h2
  EXPECT_FALSE(p.inside({1.5, 0, 0}));
  Prism open(SplineKind::Linear, false, -1.0, 2.0, sq, true);
  EXPECT_EQ(crossings(open, {0.2, 5, 0.3}, {0, -1, 0}).size(), 0u);
}

TEST(Prism, CurvedOutlinesAgreeWithInside) {
  std::vector<Vec2> quad = {{0.8, 0},     {1, 0.5},    {0, 1},  {-1, 0.3},
                            {-0.5, -0.9}, {0.8, -0.6}, {1, 0.5}};
  std::vector<Vec2> cubic = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  std::vector<Vec2> bez = {{-1, 0}, {-1, 1}, {1, 1}, {1, 0}, {1, 0}, {1, -1}, {-1, -1}, {-1, 0}};
  Prism a(SplineKind::Quadratic, false, 0, 1, quad, false);
  Prism b(SplineKind::Cubic, false, -1, 0.6, cubic, false);
  Prism c(SplineKind::Bezier, true, 0.2, 1, bez, false);
  expect_crossings_flip_inside(a, a.bounds(), 1);
  expect_crossings_flip_inside(b, b.bounds(), 2);
  expect_crossings_flip_inside(c, c.bounds(), 3);
}

TEST(Prism, ConicSweepScalesTheOutlineWithHeight) {
  std::vector<Vec2> sq = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
  Prism p(SplineKind::Linear, true, 0.5, 1.0, sq, false);
  // At y = 0.75 the square's half width is 0.75.
  LocalCrossings c = crossings(p, {-5, 0.75, 0}, {1, 0, 0});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 4.25, 1e-13);
  EXPECT_NEAR(c[1].t, 5.75, 1e-13);
  // The side's normal leans away from the apex: along (1, -1, 0) / sqrt 2 on +x.
  Vec3 n = p.normal({0.75, 0.75, 0}, c[1]);
  EXPECT_NEAR(std::abs(n.x), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(std::abs(n.y), std::sqrt(0.5), 1e-12);
  EXPECT_LT(n.x * n.y, 0.0);
  EXPECT_TRUE(p.inside({0.7, 0.75, 0}));
  EXPECT_FALSE(p.inside({0.8, 0.75, 0}));
  Bounds b = p.bounds();
  expect_vec_near(b.lo, {-1, 0.5, -1}, 0.0);
  expect_vec_near(b.hi, {1, 1, 1}, 0.0);
  expect_crossings_flip_inside(p, b, 4);
}

}  // namespace
}  // namespace lucent
