// Area lights: grid point positions (square, circular), the soft shadow as
// the mean of POV-Ray's recursive corner subdivision, the adaptive level's
// effect on which grid points are tested, orient, and area_illumination.
#include <gtest/gtest.h>

#include "core/render/whitted.h"
#include "core/scene/scene.h"

namespace lucent {
namespace {

// A white floor (y = 0, diffuse 1, no ambient) lit from straight above by
// `light`; a small opaque blocker may hide some grid points.
SceneDesc floor_scene(const LightDesc& light, bool blocker, Vec3 blocker_at = {0.0, 5.0, 0.0}) {
  SceneDesc s;
  s.lights.push_back(light);
  MaterialDesc white;
  white.pigment = PigmentDesc::solid(Color(1.0));
  white.finish.ambient = Color(0.0);
  white.finish.diffuse = 1.0;
  int m = s.add_material(white);
  ObjectDesc floor;
  floor.shape = PlaneDesc{{0.0, 1.0, 0.0}, 0.0};
  floor.material = m;
  s.objects.push_back(floor);
  if (blocker) {
    ObjectDesc b;
    b.shape = SphereDesc{blocker_at, 0.2};
    b.material = m;
    s.objects.push_back(b);
  }
  return s;
}

// A line light along x at height 10: grid points x = -2 .. 2.
LightDesc line_light(int n) {
  LightDesc l;
  l.position = {0.0, 10.0, 0.0};
  l.color = Color(1.0);
  l.area = true;
  l.axis1 = {4.0, 0.0, 0.0};
  l.axis2 = {0.0, 0.0, 0.0};
  l.size1 = n;
  l.size2 = 1;
  return l;
}

struct Traced {
  double value;
  uint64_t shadow_rays;
};

Traced trace_floor(const SceneDesc& desc, const Vec3& at) {
  auto scene = Scene::build(desc);
  WhittedIntegrator integrator(*scene, 0);
  RayCounters counters;
  Vec3 eye = at + Vec3(0.0, 1.0, -1.0);
  SampleColor c = integrator.trace_camera({eye, glm::normalize(at - eye)}, counters);
  return {c.r, counters.shadow};
}

TEST(AreaLight, GridPointsSpanTheAxesFromCorner) {
  LightDesc d = line_light(5);
  d.axis2 = {0.0, 0.0, 2.0};
  d.size2 = 3;
  Light l(d);
  Vec3 a1, a2;
  l.area_axes(Vec3(0.0), a1, a2);
  EXPECT_EQ(a1, d.axis1);  // no orient: the axes as given
  Vec3 first = l.grid_offset(0, 0, a1, a2), last = l.grid_offset(4, 2, a1, a2);
  EXPECT_NEAR(first.x, -2.0, 1e-12);
  EXPECT_NEAR(first.z, -1.0, 1e-12);
  EXPECT_NEAR(last.x, 2.0, 1e-12);
  EXPECT_NEAR(last.z, 1.0, 1e-12);
  Vec3 mid = l.grid_offset(2, 1, a1, a2);
  EXPECT_NEAR(glm::length(mid), 0.0, 1e-12);
}

TEST(AreaLight, CircularMapsTheSquareOntoADisc) {
  LightDesc d = line_light(5);
  d.axis2 = {0.0, 0.0, 4.0};
  d.size2 = 5;
  d.circular = true;
  Light l(d);
  Vec3 a1 = d.axis1, a2 = d.axis2;
  // The square's corner lands on the circle of radius 2 (half the axis),
  // apart from POV-Ray's 0.001 nudge that keeps the centre off (0, 0).
  Vec3 corner = l.grid_offset(0, 0, a1, a2);
  EXPECT_NEAR(glm::length(corner), 4.0 * 0.499, 1e-9);
  // The centre (0.001, 0.001) is scaled by max/length = 1/sqrt(2).
  Vec3 centre = l.grid_offset(2, 2, a1, a2);
  EXPECT_NEAR(centre.x, 0.004 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(centre.z, 0.004 / std::sqrt(2.0), 1e-9);
}

TEST(AreaLight, OrientTurnsTheAxesSquareToTheRay) {
  LightDesc d = line_light(3);
  d.axis2 = {0.0, 0.0, 1.0};
  d.size2 = 3;
  d.orient = true;
  d.circular = true;
  Light l(d);
  Vec3 p{5.0, 0.0, 3.0};
  Vec3 a1, a2;
  l.area_axes(p, a1, a2);
  Vec3 to_light = glm::normalize(d.position - p);
  EXPECT_NEAR(glm::dot(a1, to_light), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(a2, to_light), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(a1), 4.0, 1e-12);  // both take axis1's length
  EXPECT_NEAR(glm::length(a2), 4.0, 1e-12);
}

TEST(AreaLight, UnblockedAreaLightMatchesThePointLight) {
  LightDesc point = line_light(5);
  point.area = false;
  double lit_point = trace_floor(floor_scene(point, false), Vec3(0.0)).value;
  double lit_area = trace_floor(floor_scene(line_light(5), false), Vec3(0.0)).value;
  EXPECT_NEAR(lit_point, 1.0, 1e-9);  // straight down, N.L = 1
  EXPECT_NEAR(lit_area, lit_point, 1e-12);  // colour taken at the centre, every point lit
}

TEST(AreaLight, TwoPointLineHalfBlockedGivesHalfTheLight) {
  // Grid points at x = -2 and x = 2; a blocker on the way to x = -2 only.
  LightDesc l = line_light(2);
  Traced t = trace_floor(floor_scene(l, true, Vec3(-1.0, 5.0, 0.0)), Vec3(0.0));
  EXPECT_NEAR(t.value, 0.5, 1e-9);
  EXPECT_EQ(t.shadow_rays, 2u);  // each grid point tested once
}

TEST(AreaLight, FullSubdivisionTestsEveryGridPoint) {
  // Without adaptive, POV-Ray subdivides down to single steps: all 5 points,
  // and a blocker hiding only the middle one darkens the light. The regions
  // [0,2] and [2,4] each average (lit + mean(lit, dark)) / 2 = 0.75.
  Traced t = trace_floor(floor_scene(line_light(5), true, Vec3(0.0, 5.0, 0.0)), Vec3(0.0));
  EXPECT_EQ(t.shadow_rays, 5u);
  EXPECT_NEAR(t.value, 0.75, 1e-9);
}

TEST(AreaLight, AdaptiveZeroTestsOnlyTheCornersWhenTheyAgree) {
  LightDesc l = line_light(5);
  l.adaptive = 0;
  Traced t = trace_floor(floor_scene(l, true, Vec3(0.0, 5.0, 0.0)), Vec3(0.0));
  EXPECT_EQ(t.shadow_rays, 2u);  // both ends lit: no subdivision, the middle shadow is missed
  EXPECT_NEAR(t.value, 1.0, 1e-9);
  l.adaptive = 1;  // one forced level finds the middle point, and then its neighbours
  t = trace_floor(floor_scene(l, true, Vec3(0.0, 5.0, 0.0)), Vec3(0.0));
  EXPECT_EQ(t.shadow_rays, 5u);
  EXPECT_NEAR(t.value, 0.75, 1e-9);
}

TEST(AreaLight, AdaptiveSubdividesWhereCornersDiffer) {
  LightDesc l = line_light(5);
  l.adaptive = 0;
  // Hide the x = -2 end: the ends differ by 3 > 0.1, so [0,4] splits; [0,2]
  // differs again and splits, [2,4] agrees and its middle point x = 1 is
  // never tested.
  Traced t = trace_floor(floor_scene(l, true, Vec3(-1.0, 5.0, 0.0)), Vec3(0.0));
  EXPECT_EQ(t.shadow_rays, 4u);
  // [0,2]: mean(mean(dark, lit), mean(lit, lit)) = 0.75; [2,4]: 1.
  EXPECT_NEAR(t.value, 0.875, 1e-9);
}

TEST(AreaLight, JitterIsRepeatableAndStaysNearTheGrid) {
  LightDesc l = line_light(2);
  l.jitter = true;
  SceneDesc s = floor_scene(l, true, Vec3(-1.0, 5.0, 0.0));
  double a = trace_floor(s, Vec3(0.0)).value, b = trace_floor(s, Vec3(0.0)).value;
  EXPECT_EQ(a, b);
  // Jitter moves a point by at most half a step (2 units here): the blocker
  // radius 0.2 at mid-height hides x = -2 +- 0.4 only, so the far end stays lit.
  EXPECT_GE(a, 0.5 - 1e-9);
}

TEST(AreaLight, AreaIlluminationLightsFromEachGridPoint) {
  // A wide line light over the floor point: with area_illumination each grid
  // point lights from its own direction (here a smaller N.L off-centre),
  // while the default model uses the centre's direction for all of them.
  LightDesc l = line_light(3);
  l.axis1 = {16.0, 0.0, 0.0};
  double centre_only = trace_floor(floor_scene(l, false), Vec3(0.0)).value;
  l.area_illumination = true;
  double full = trace_floor(floor_scene(l, false), Vec3(0.0)).value;
  EXPECT_NEAR(centre_only, 1.0, 1e-9);
  // Points at x = -8, 0, 8 at height 10: N.L = 10/sqrt(164) for the outer two.
  double outer = 10.0 / std::sqrt(164.0);
  EXPECT_NEAR(full, (1.0 + 2.0 * outer) / 3.0, 1e-9);
}

}  // namespace
}  // namespace lucent
