// Tests for SolidClipped (POV-Ray clipped_by): crossings kept only inside the
// clips, membership, bounds, transforms, and inversion in a difference.
#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/geometry/box.h"
#include "core/geometry/plane.h"
#include "core/geometry/solid.h"
#include "core/geometry/sphere.h"

namespace lucent {
namespace {

std::unique_ptr<Solid> leaf(std::unique_ptr<Shape> s, const Transform& t = Transform()) {
  return std::make_unique<SolidLeaf>(std::move(s), t);
}

TEST(SolidClipped, SphereCutByPlaneKeepsTheLowerCrossings) {
  std::vector<std::unique_ptr<Solid>> clips;
  clips.push_back(leaf(std::make_unique<Plane>(Vec3(0, 1, 0), 0.5)));  // y <= 0.5
  SolidClipped s(leaf(std::make_unique<Sphere>(Vec3(0), 1.0)), std::move(clips));
  SurfaceHits hits;
  s.intersect_all(Ray{{0, -5, 0}, {0, 1, 0}}, 0.0, kInfinity, hits);
  ASSERT_EQ(hits.size(), 1u);  // the top crossing, at y = 1, is cut away
  EXPECT_DOUBLE_EQ(hits[0].t, 4.0);
  hits.clear();
  s.intersect_all(Ray{{-5, 0.8, 0}, {1, 0, 0}}, 0.0, kInfinity, hits);
  EXPECT_TRUE(hits.empty());
  EXPECT_TRUE(s.inside({0, 0, 0}));
  EXPECT_FALSE(s.inside({0, 0.7, 0}));
  Bounds b = s.bounds();  // the plane's bounds are infinite: the sphere's
  EXPECT_DOUBLE_EQ(b.hi.y, 1.0);
}

TEST(SolidClipped, BoundsShrinkToTheClipAndTransformsApply) {
  std::vector<std::unique_ptr<Solid>> clips;
  clips.push_back(
      leaf(std::make_unique<Box>(Vec3(-0.5), Vec3(0.5)), Transform::translate({3, 0, 0})));
  SolidClipped s(leaf(std::make_unique<Sphere>(Vec3(0), 1.0), Transform::translate({3, 0, 0})),
                 std::move(clips));
  Bounds b = s.bounds();
  EXPECT_DOUBLE_EQ(b.lo.x, 2.5);
  EXPECT_DOUBLE_EQ(b.hi.x, 3.5);
  SurfaceHits hits;
  s.intersect_all(Ray{{3, 0, -5}, {0, 0, 1}}, 0.0, kInfinity, hits);
  EXPECT_TRUE(hits.empty());  // the sphere's poles at z = +-1 lie outside the box
  EXPECT_THROW(SolidClipped(leaf(std::make_unique<Sphere>(Vec3(0), 1.0)), {}), Error);
}

TEST(SolidClipped, InvertedInADifferenceTheClipStillLimits) {
  // box minus (sphere clipped to z <= 0). POV-Ray's Inside_Object asks the
  // clip first, even of an inverted object, so past the clip plane nothing is
  // inside the inverted child and the difference ends there too.
  std::vector<std::unique_ptr<Solid>> clips;
  clips.push_back(leaf(std::make_unique<Plane>(Vec3(0, 0, 1), 0.0)));
  std::vector<std::unique_ptr<Solid>> kids;
  kids.push_back(leaf(std::make_unique<Box>(Vec3(-2), Vec3(2))));
  kids.push_back(std::make_unique<SolidClipped>(leaf(std::make_unique<Sphere>(Vec3(0), 1.0)),
                                                std::move(clips)));
  SolidCsg d(SolidCsg::Op::Difference, std::move(kids));
  EXPECT_FALSE(d.inside({0, 0, -0.5}));   // in the clipped sphere: subtracted
  EXPECT_TRUE(d.inside({1.5, 0, -1.5}));  // in the box, in the clip, outside the sphere
  EXPECT_FALSE(d.inside({1.5, 0, 1.5}));  // beyond the clip
  SurfaceHits hits;
  d.intersect_all(Ray{{0, 0, -5}, {0, 0, 1}}, 0.0, kInfinity, hits);
  // Box front face at z = -2, sphere at z = -1 (kept: inside the box and the clip).
  ASSERT_GE(hits.size(), 2u);
  EXPECT_DOUBLE_EQ(hits[0].t, 3.0);
  EXPECT_DOUBLE_EQ(hits[1].t, 4.0);
  EXPECT_TRUE(hits[1].flip);
}

}  // namespace
}  // namespace lucent
