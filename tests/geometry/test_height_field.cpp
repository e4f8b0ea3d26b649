// Tests for HeightField: heights and triangles over the unit square, the
// cell walk against a brute-force plane, water_level, inside and normals.
#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/geometry/height_field.h"
#include "shape_test_util.h"

namespace lucent {
namespace {

using test::crossings;
using test::expect_vec_near;

TEST(HeightField, RampIsAPlaneAndTheImageTopRowIsFarZ) {
  // 5 x 3 heights rising with x: h = 16384 x (x in vertices), the same in every row.
  std::vector<double> h;
  for (int row = 0; row < 3; ++row)
    for (int x = 0; x < 5; ++x) h.push_back(16384.0 * x);
  HeightField f(5, 3, h, false, 0.0);
  // y = h / 65536 = x_unit * 4 * 16384 / 65536 = x_unit.
  for (double x : {0.1, 0.37, 0.5, 0.83}) {
    LocalCrossings c = crossings(f, {x, 5.0, 0.4}, {0, -1, 0});
    ASSERT_EQ(c.size(), 1u) << x;
    EXPECT_NEAR(5.0 - c[0].t, x, 1e-12);
    Vec3 n = f.normal({x, x, 0.4}, c[0]);
    expect_vec_near(n, glm::normalize(Vec3(-1, 1, 0)), 1e-12);
  }
  // A slanted ray crossing many cells meets the plane y = x once.
  LocalCrossings c = crossings(f, {-1, 0.2, 0.05}, {1, 0.1, 0.09});
  ASSERT_EQ(c.size(), 1u);
  Vec3 p = Vec3(-1, 0.2, 0.05) + c[0].t * Vec3(1, 0.1, 0.09);
  EXPECT_NEAR(p.y, p.x, 1e-12);
  EXPECT_TRUE(f.inside({0.5, 0.4, 0.5}));
  EXPECT_FALSE(f.inside({0.5, 0.6, 0.5}));
  EXPECT_FALSE(f.inside({1.5, 0.0, 0.5}));
  Bounds b = f.bounds();
  EXPECT_NEAR(b.hi.y, 1.0, 1e-6);
  // The image's top row is at z = 1: a field high only in its first row.
  std::vector<double> top = {65535, 65535, 0, 0, 0, 0};
  HeightField g(2, 3, top, false, 0.0);
  // Between its last two rows (z_cell 1 .. 2) the field rises as 65535 (z_cell - 1).
  double y = 65535.0 * (2.0 * 0.999 - 1.0) / 65536.0;
  EXPECT_NEAR(5.0 - crossings(g, {0.5, 5.0, 0.999}, {0, -1, 0}).at(0).t, y, 1e-12);
  EXPECT_NEAR(5.0 - crossings(g, {0.5, 5.0, 0.2}, {0, -1, 0}).at(0).t, 0.0, 1e-12);
}

TEST(HeightField, WaterLevelHidesTheLowPartAndSmoothNormalsBlend) {
  std::vector<double> h = {0, 0, 0, 0, 60000, 0, 0, 0, 0};  // a spike in the middle
  HeightField dry(3, 3, h, false, 0.0);
  HeightField wet(3, 3, h, false, 0.5);
  EXPECT_EQ(crossings(dry, {0.1, 5.0, 0.1}, {0, -1, 0}).size(), 1u);
  EXPECT_TRUE(crossings(wet, {0.1, 5.0, 0.1}, {0, -1, 0}).empty());   // below the water
  EXPECT_EQ(crossings(wet, {0.5, 5.0, 0.5}, {0, -1, 0}).size(), 1u);  // the spike's top
  EXPECT_TRUE(wet.inside({0.1, 0.3, 0.1}));  // under water counts as inside
  HeightField smooth(3, 3, h, true, 0.0);
  LocalCrossings c = crossings(smooth, {0.5, 5.0, 0.5}, {0, -1, 0});
  ASSERT_EQ(c.size(), 1u);
  Vec3 n = smooth.normal({0.5, 60000.0 / 65536.0, 0.5}, c[0]);
  EXPECT_NEAR(n.y, 1.0, 1e-4);  // at the peak the four slopes cancel
  EXPECT_THROW(HeightField(1, 3, {0, 0, 0}, false, 0.0), Error);
}

}  // namespace
}  // namespace lucent
