// Tests for superellipsoid (sphere and near-box limits, crossings against
// inside, normals) and blob (one sphere's known radius, the cylinder
// capsule, negative strength, crossings against inside, normals).
#include <gtest/gtest.h>

#include <random>

#include "core/base/error.h"
#include "core/geometry/blob.h"
#include "core/geometry/superellipsoid.h"
#include "shape_test_util.h"

namespace lucent {
namespace {

using test::crossings;
using test::expect_vec_near;

// For random rays through the bounds, `side` (inside, or for a blob the sign
// of field - threshold) flips across every crossing.
template <class Side>
void expect_flips_by(const Shape& s, unsigned seed, Side side) {
  Bounds b = s.bounds();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int r = 0; r < 300; ++r) {
    Vec3 a = b.lo + (b.hi - b.lo) * Vec3(u(rng), u(rng), u(rng));
    Vec3 e = b.lo + (b.hi - b.lo) * Vec3(u(rng), u(rng), u(rng));
    Vec3 o = a - 3.0 * (e - a);
    LocalCrossings c = crossings(s, o, e - a);
    for (size_t i = 0; i < c.size(); ++i) {
      double gb = i ? c[i].t - c[i - 1].t : 1.0, ga = i + 1 < c.size() ? c[i + 1].t - c[i].t : 1.0;
      double h = 1e-4 * std::min(gb, ga);
      if (h < 1e-9) continue;
      Ray ray{o, e - a};
      EXPECT_NE(side(ray.at(c[i].t - h)), side(ray.at(c[i].t + h)))
          << "o=" << o.x << "," << o.y << "," << o.z << " d=" << (e - a).x << "," << (e - a).y
          << "," << (e - a).z << " i=" << i << " of " << c.size() << " t=" << c[i].t;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

void expect_flips(const Shape& s, unsigned seed) {
  expect_flips_by(s, seed, [&](const Vec3& p) { return s.inside(p); });
}

// A blob's inside() has POV-Ray's tolerance of 1e-6 below the threshold, so a
// ray that dips out of the field by less looks inside throughout: test the
// field itself.
void expect_field_flips(const Blob& b, double threshold, unsigned seed) {
  expect_flips_by(b, seed, [&](const Vec3& p) { return b.field(p) > threshold; });
}

TEST(Superellipsoid, UnitExponentsMakeTheUnitSphere) {
  Superellipsoid s(1.0, 1.0);
  LocalCrossings c = crossings(s, {0.3, 0.2, -5}, {0, 0, 1});
  ASSERT_EQ(c.size(), 2u);
  double h = std::sqrt(1.0 - 0.09 - 0.04);
  EXPECT_NEAR(c[0].t, 5.0 - h, 1e-12);
  EXPECT_NEAR(c[1].t, 5.0 + h, 1e-12);
  Vec3 p(0.3, 0.2, -h);
  expect_vec_near(s.normal(p, c[0]), p, 1e-10);
  EXPECT_TRUE(s.inside({0.5, 0.5, 0.5}));
  EXPECT_FALSE(s.inside({0.6, 0.6, 0.6}));
  expect_flips(s, 11);
}

TEST(Superellipsoid, SmallExponentsApproachTheBox) {
  Superellipsoid s(0.1, 0.1);
  LocalCrossings c = crossings(s, {0.5, 0.5, -5}, {0, 0, 1});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 4.0, 0.05);
  EXPECT_NEAR(s.normal({0.5, 0.5, -0.999}, c[0]).z, -1.0, 1e-3);
  EXPECT_TRUE(s.inside({0.9, 0.9, 0.9}));
  expect_flips(s, 12);
  Superellipsoid star(3.0, 2.5);  // pinched: concave faces
  EXPECT_FALSE(star.inside({0.5, 0.5, 0}));
  EXPECT_TRUE(star.inside({0.9, 0, 0}));
  expect_flips(star, 13);
  EXPECT_THROW(Superellipsoid(0.0, 1.0), Error);
}

TEST(Blob, OneSphereHasTheRadiusWhereTheFieldMeetsTheThreshold) {
  // strength (1 - r^2/R^2)^2 = threshold: r = R sqrt(1 - sqrt(t/s)).
  Blob b({{false, {0, 0, 0}, {}, 2.0, 1.0}}, 0.25);
  double r = 2.0 * std::sqrt(1.0 - 0.5);
  LocalCrossings c = crossings(b, {0, 0, -5}, {0, 0, 1});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 5.0 - r, 1e-12);
  EXPECT_NEAR(c[1].t, 5.0 + r, 1e-12);
  expect_vec_near(b.normal({0, 0, -r}, c[0]), {0, 0, -1}, 1e-12);
  EXPECT_TRUE(b.inside({0, r * 0.99, 0}));
  EXPECT_FALSE(b.inside({0, r * 1.01, 0}));
}

TEST(Blob, CylinderIsACapsuleAndNegativeStrengthCarves) {
  Blob cap({{true, {0, 0, 0}, {0, 2, 0}, 1.0, 1.0}}, 0.25);
  double r = std::sqrt(0.5);
  // Across the body and beyond the apex along the axis.
  LocalCrossings c = crossings(cap, {-3, 1, 0}, {1, 0, 0});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 3.0 - r, 1e-12);
  c = crossings(cap, {0, 5, 0}, {0, -1, 0});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].t, 3.0 - r, 1e-12);
  EXPECT_NEAR(c[1].t, 5.0 + r, 1e-12);
  expect_field_flips(cap, 0.25, 21);
  Blob carved({{false, {0, 0, 0}, {}, 1.5, 1.0}, {false, {1, 0, 0}, {}, 1.0, -2.0}}, 0.3);
  EXPECT_TRUE(carved.inside({-0.5, 0, 0}));
  EXPECT_FALSE(carved.inside({0.9, 0, 0}));
  expect_field_flips(carved, 0.3, 22);
  Blob pair({{false, {-0.5, 0, 0}, {}, 1.0, 1.0},
             {false, {0.6, 0.2, 0}, {}, 0.8, 1.0},
             {true, {0, -1, 0}, {0.3, 1, 0.2}, 0.5, 2.0}},
            0.5);
  expect_field_flips(pair, 0.5, 23);
}

}  // namespace
}  // namespace lucent
