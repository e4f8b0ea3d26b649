// POV-Ray radiosity in the Whitted integrator: a floor under a uniform
// background gathers exactly background * diffuse * brightness (gray_threshold
// desaturating it); a shadowed floor gets light only through interreflection,
// more with recursion_limit 2 than 1, linear in brightness at one bounce;
// finish ambient is ignored under radiosity (kept for #version 3.6); nothing is
// gathered where diffuse is 0; and the samples repeat.
#include <gtest/gtest.h>

#include "core/render/whitted.h"
#include "core/scene/scene.h"

namespace lucent {
namespace {

MaterialDesc matte(Color pigment, double diffuse, double ambient = 0.0) {
  MaterialDesc m;
  m.pigment = PigmentDesc::solid(pigment);
  m.finish.ambient = Color(ambient);
  m.finish.diffuse = diffuse;
  return m;
}

ObjectDesc object(ShapeDesc shape, int material) {
  ObjectDesc o;
  o.shape = std::move(shape);
  o.material = material;
  return o;
}

// A floor (y = 0) and, when `shade`, an opaque roof (y = 1 .. 1.1 over
// |x|, |z| < 1.5) between it and a light at y = 10, and a wall at x = 2.5
// that the light reaches: the floor under the roof sees no light directly,
// only what the wall and the floor beside it send back.
SceneDesc floor_scene(bool radiosity, bool shade, double ambient = 0.0) {
  SceneDesc s;
  int m = s.add_material(matte(Color(0.8), 1.0, ambient));
  s.objects.push_back(object(PlaneDesc{{0.0, 1.0, 0.0}, 0.0}, m));
  if (shade) {
    s.objects.push_back(object(BoxDesc{{-1.5, 1.0, -1.5}, {1.5, 1.1, 1.5}}, m));
    s.objects.push_back(object(BoxDesc{{2.5, 0.0, -4.0}, {2.6, 4.0, 4.0}}, m));
    LightDesc l;
    l.position = {0.0, 10.0, 0.0};
    l.color = Color(1.0);
    s.lights.push_back(l);
  }
  s.globals.radiosity.enabled = radiosity;
  return s;
}

struct Traced {
  Color colour;
  uint64_t gather_rays;
};

// The colour seen looking down at `at` on the floor.
Traced trace_floor(const SceneDesc& desc, const Vec3& at = {0.0, 0.0, 0.0}, int samples = 256) {
  auto scene = Scene::build(desc);
  WhittedIntegrator integrator(*scene, 0, {samples, 1});
  RayCounters counters;
  Vec3 eye = at + Vec3(0.0, 0.5, -0.3);
  SampleColor c = integrator.trace_camera({eye, glm::normalize(at - eye)}, counters);
  return {Color(c), counters.radiosity};
}

TEST(Radiosity, UniformBackgroundGivesExactlyItsColourTimesDiffuse) {
  SceneDesc s = floor_scene(true, false);
  s.globals.background = ColorFT{Color(1.0, 0.5, 0.25), 0.0, 0.0};
  s.globals.radiosity.brightness = 1.5;
  Traced t = trace_floor(s, {0.0, 0.0, 0.0}, 64);
  EXPECT_EQ(t.gather_rays, 64u);
  // pigment 0.8 * diffuse 1 * brightness 1.5 * background.
  EXPECT_NEAR(t.colour.r, 0.8 * 1.5 * 1.0, 1e-9);
  EXPECT_NEAR(t.colour.g, 0.8 * 1.5 * 0.5, 1e-9);
  EXPECT_NEAR(t.colour.b, 0.8 * 1.5 * 0.25, 1e-9);

  s.globals.radiosity.gray_threshold = 0.5;
  Traced g = trace_floor(s, {0.0, 0.0, 0.0}, 64);
  double grey = 0.297 * 1.0 + 0.589 * 0.5 + 0.114 * 0.25;
  EXPECT_NEAR(g.colour.r, 0.8 * 1.5 * (0.5 * 1.0 + 0.5 * grey), 1e-9);
  EXPECT_NEAR(g.colour.b, 0.8 * 1.5 * (0.5 * 0.25 + 0.5 * grey), 1e-9);
}

TEST(Radiosity, ShadowedFloorIsLitOnlyByInterreflection) {
  Traced whitted = trace_floor(floor_scene(false, true));
  EXPECT_EQ(whitted.gather_rays, 0u);
  EXPECT_EQ(whitted.colour.r, 0.0);  // no ambient, no direct light under the roof

  SceneDesc s = floor_scene(true, true);
  s.globals.radiosity.recursion_limit = 1;
  Traced one = trace_floor(s);
  s.globals.radiosity.recursion_limit = 2;
  Traced two = trace_floor(s);
  EXPECT_GT(one.colour.r, 0.01);
  // The roof's underside, dark at one bounce, reflects the lit floor at two.
  EXPECT_GT(two.colour.r, one.colour.r * 1.2);
  EXPECT_GT(two.gather_rays, one.gather_rays);
  // Light outside the roof is direct and much brighter.
  EXPECT_GT(trace_floor(s, {0.0, 0.0, 2.0}).colour.r, 5.0 * two.colour.r);
}

TEST(Radiosity, BrightnessScalesOneBounceLinearly) {
  SceneDesc s = floor_scene(true, true);
  s.globals.radiosity.recursion_limit = 1;
  double base = trace_floor(s).colour.r;
  s.globals.radiosity.brightness = 2.0;
  double doubled = trace_floor(s).colour.r;
  ASSERT_GT(base, 0.0);
  EXPECT_NEAR(doubled / base, 2.0, 1e-9);
}

TEST(Radiosity, AmbientIsIgnoredUnderRadiosityButNotInLegacyScenes) {
  SceneDesc plain = floor_scene(true, true, 0.0);
  SceneDesc ambient = floor_scene(true, true, 0.5);
  EXPECT_DOUBLE_EQ(trace_floor(plain).colour.r, trace_floor(ambient).colour.r);
  ambient.globals.language_version = 3.6;
  EXPECT_GT(trace_floor(ambient).colour.r, trace_floor(plain).colour.r + 0.3);
}

TEST(Radiosity, NoGatheringWhereDiffuseIsZero) {
  SceneDesc s = floor_scene(true, true);
  s.materials[0].finish.diffuse = 0.0;
  s.materials[0].finish.emission = Color(0.25);
  Traced t = trace_floor(s);
  EXPECT_EQ(t.gather_rays, 0u);
  EXPECT_NEAR(t.colour.r, 0.8 * 0.25, 1e-12);  // emission still counts
}

TEST(Radiosity, GatheredPointsShowNoHighlights) {
  SceneDesc s = floor_scene(true, true);
  s.globals.radiosity.recursion_limit = 1;
  // A shiny sphere beside the roof, lit by the light, seen by the floor's gather rays.
  MaterialDesc shiny = matte(Color(0.5), 0.5);
  int m = s.add_material(shiny);
  s.objects.push_back(object(SphereDesc{{1.9, 0.5, 0.0}, 0.4}, m));
  double plain = trace_floor(s).colour.r;
  s.materials[size_t(m)].finish.phong = 1.0;
  s.materials[size_t(m)].finish.phong_size = 2.0;  // broad: gather rays would catch it
  s.materials[size_t(m)].finish.specular = 1.0;
  EXPECT_DOUBLE_EQ(trace_floor(s).colour.r, plain);
  // The camera's own rays do show them.
  s.materials[size_t(m)].finish.diffuse = 0.0;
  SceneDesc whitted = s;
  whitted.globals.radiosity.enabled = false;
  auto scene = Scene::build(whitted);
  WhittedIntegrator w(*scene, 0);
  RayCounters c;
  Vec3 eye(1.9, 0.5, -3.0);
  Vec3 to_light = glm::normalize(Vec3(0.0, 10.0, 0.0) - Vec3(1.9, 0.5, -0.4));
  Vec3 half = glm::normalize(to_light + glm::normalize(eye - Vec3(1.9, 0.5, -0.4)));
  Vec3 target = Vec3(1.9, 0.5, 0.0) + 0.4 * half;
  EXPECT_GT(w.trace_camera({eye, glm::normalize(target - eye)}, c).r, 0.2);
}

TEST(Radiosity, NoRadiosityObjectsHideFromGatherRays) {
  SceneDesc s = floor_scene(true, false);
  s.globals.background = ColorFT{Color(1.0), 0.0, 0.0};
  s.globals.radiosity.recursion_limit = 1;
  // A black roof over the point (the camera does not see it) blocks most of the sky...
  int black = s.add_material(matte(Color(0.0), 0.0));
  s.objects.push_back(object(BoxDesc{{-5.0, 0.2, -5.0}, {5.0, 0.3, 5.0}}, black));
  s.objects.back().flags.no_image = true;
  double covered = trace_floor(s).colour.r;
  EXPECT_LT(covered, 0.3);
  // ... unless radiosity rays do not see it.
  s.objects.back().flags.no_radiosity = true;
  EXPECT_NEAR(trace_floor(s).colour.r, 0.8, 1e-9);
}

TEST(Radiosity, RendersRepeatAndMoreSamplesConverge) {
  SceneDesc s = floor_scene(true, true);
  Traced a = trace_floor(s), b = trace_floor(s);
  EXPECT_EQ(a.colour.r, b.colour.r);
  double fine = trace_floor(s, {0.2, 0.0, 0.1}, 65536).colour.r;
  double coarse = trace_floor(s, {0.2, 0.0, 0.1}, 1024).colour.r;
  // Measured: 1024 samples land within 2% of 65536 here; 64 samples were 23% off.
  EXPECT_NEAR(coarse, fine, 0.05 * fine);
}

}  // namespace
}  // namespace lucent
