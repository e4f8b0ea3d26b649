// sky_sphere, background and fog on single rays (POV-Ray 3.7's ComputeSky and
// ComputeFog formulas, checked against hand-computed values), and the
// working-gamma conversion of the rendered film (assumed_gamma, legacy mode).
#include <gtest/gtest.h>

#include <cmath>

#include "core/render/renderer.h"
#include "core/render/whitted.h"
#include "core/scene/scene.h"

namespace lucent {
namespace {

SampleColor trace(const SceneDesc& desc, const Ray& ray) {
  auto scene = Scene::build(desc);
  WhittedIntegrator integrator(*scene, 0);
  RayCounters counters;
  return integrator.trace_camera(ray, counters);
}

const Ray kUp{{0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};

// An opaque wall at z = `at`, with ambient 1 and pigment `rgb` (no lights).
SceneDesc wall_scene(double at, const Color& rgb) {
  SceneDesc s;
  MaterialDesc m;
  m.pigment = PigmentDesc::solid(rgb);
  m.finish.ambient = Color(1.0);
  m.finish.diffuse = 0.0;
  ObjectDesc o;
  o.shape = PlaneDesc{{0.0, 0.0, -1.0}, -at};
  o.material = s.add_material(m);
  s.objects.push_back(o);
  return s;
}

TEST(SkySphere, MissedRaysShowTheBackgroundWithoutASky) {
  SceneDesc s;
  s.globals.background = ColorFT{Color(0.2, 0.3, 0.4), 0.5, 0.5};
  SampleColor c = trace(s, kUp);
  EXPECT_NEAR(c.r, 0.2, 1e-12);  // filter and transmit of the background ignored
  EXPECT_NEAR(c.b, 0.4, 1e-12);
  EXPECT_EQ(c.w, 0.0);
}

TEST(SkySphere, LayersFilterTheLayersAndBackgroundBelow) {
  SceneDesc s;
  s.globals.background.rgb = Color(0.0, 0.0, 1.0);
  SkySphereDesc sky;
  sky.pigments.push_back(PigmentDesc::solid(Color(1.0, 0.0, 0.0)));  // inner: opaque red
  sky.pigments.push_back(PigmentDesc::solid(Color(0.0, 1.0, 0.0), 0.5, 0.25));  // outer
  sky.emission = Color(0.5);
  s.sky_sphere.push_back(sky);
  SampleColor c = trace(s, kUp);
  // Outer: green * opacity 0.25 * emission 0.5; lets rgb*0.5 + 0.25 through:
  // (0.25, 0.75, 0.25). Inner red, opaque: 1 * 0.25 * emission. Background: nothing left.
  EXPECT_NEAR(c.r, 0.25 * 0.5, 1e-12);
  EXPECT_NEAR(c.g, 0.25 * 0.5, 1e-12);
  EXPECT_NEAR(c.b, 0.0, 1e-12);
}

TEST(SkySphere, TransparentSkyShowsTheBackground) {
  SceneDesc s;
  s.globals.background.rgb = Color(0.0, 0.0, 1.0);
  SkySphereDesc sky;
  sky.pigments.push_back(PigmentDesc::solid(Color(1.0, 0.0, 0.0), 0.0, 0.6));
  s.sky_sphere.push_back(sky);
  SampleColor c = trace(s, kUp);
  EXPECT_NEAR(c.r, 0.4, 1e-12);
  EXPECT_NEAR(c.b, 0.6, 1e-12);
}

TEST(SkySphere, Pre37ScenesMultiplyTheLayersFilterAndTransmit) {
  SceneDesc s;
  s.globals.background.rgb = Color(0.0, 0.0, 1.0);
  s.globals.language_version = 3.6;
  SkySphereDesc sky;
  sky.pigments.push_back(PigmentDesc::solid(Color(1.0, 0.0, 0.0), 0.0, 0.6));
  sky.pigments.push_back(PigmentDesc::solid(Color(0.0, 1.0, 0.0), 0.0, 0.5));
  s.sky_sphere.push_back(sky);
  SampleColor c = trace(s, kUp);
  // Outer green: 0.5 of it; then trans = 0 filter + 0.5 transmit; inner red:
  // 0.5 * 0.4. The background sees the product's transmit 0.3.
  EXPECT_NEAR(c.g, 0.5, 1e-12);
  EXPECT_NEAR(c.r, 0.2, 1e-12);
  EXPECT_NEAR(c.b, 0.3, 1e-12);
}

TEST(SkySphere, TheSkyTransformTurnsThePigment) {
  SceneDesc s;
  SkySphereDesc sky;
  PigmentDesc g;
  g.pattern = PatternKind::Gradient;
  g.params.gradient = {0.0, 1.0, 0.0};
  g.map = {{0.0, std::make_shared<PigmentDesc>(PigmentDesc::solid(Color(0.0)))},
           {1.0, std::make_shared<PigmentDesc>(PigmentDesc::solid(Color(1.0)))}};
  sky.pigments.push_back(g);
  s.sky_sphere.push_back(sky);
  double straight = trace(s, {{0.0, 0.0, 0.0}, glm::normalize(Vec3(0.0, 0.5, 1.0))}).r;
  s.sky_sphere[0].transform = Transform::rotate({-30.0, 0.0, 0.0});
  double turned = trace(s, {{0.0, 0.0, 0.0}, glm::normalize(Vec3(0.0, 0.5, 1.0))}).r;
  EXPECT_NEAR(straight, 0.5 / std::sqrt(1.25), 1e-9);
  EXPECT_GT(std::fabs(turned - straight), 0.1);
}

TEST(Fog, ConstantFogOverAHitDistance) {
  SceneDesc s = wall_scene(10.0, Color(1.0, 0.0, 0.0));
  FogDesc f;
  f.distance = 5.0;
  f.color.rgb = Color(0.0, 0.0, 1.0);
  s.fogs.push_back(f);
  SampleColor c = trace(s, {{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}});
  double att = std::exp(-10.0 / 5.0);
  EXPECT_NEAR(c.r, att, 1e-9);
  EXPECT_NEAR(c.b, 1.0 - att, 1e-9);
}

TEST(Fog, MissedRaysSeeOnlyFogDownToItsTransmit) {
  SceneDesc s;
  s.globals.background.rgb = Color(1.0, 0.0, 0.0);
  FogDesc f;
  f.distance = 5.0;
  f.color = ColorFT{Color(0.0, 0.0, 1.0), 0.5, 0.3};
  s.fogs.push_back(f);
  SampleColor c = trace(s, kUp);
  // att = max(exp(-2e10/5), transmit 0.3); the filter tints what gets
  // through: 0.3 * (0.5 + 0.5 * rgb).
  EXPECT_NEAR(c.r, 0.3 * 0.5, 1e-9);
  EXPECT_NEAR(c.b, 0.7, 1e-9);
}

TEST(Fog, TwoFogsMultiplyTheirAttenuation) {
  SceneDesc s = wall_scene(4.0, Color(1.0));
  FogDesc a, b;
  a.distance = 4.0;
  b.distance = 8.0;
  a.color.rgb = b.color.rgb = Color(0.0);
  s.fogs = {a, b};
  SampleColor c = trace(s, {{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}});
  EXPECT_NEAR(c.g, std::exp(-1.0) * std::exp(-0.5), 1e-9);
}

TEST(Fog, GroundFogDensityAtAConstantHeight) {
  SceneDesc s = wall_scene(10.0, Color(1.0));
  FogDesc f;
  f.type = 2;
  f.distance = 5.0;
  f.offset = 1.0;
  f.alt = 2.0;
  s.fogs.push_back(f);
  // A level ray at y = 3: y' = (3 - 1)/2 = 1, density 1/(1 + 1) = 0.5.
  SampleColor high = trace(s, {{0.0, 3.0, 0.0}, {0.0, 0.0, 1.0}});
  EXPECT_NEAR(high.g, std::exp(-10.0 * 0.5 / 5.0), 1e-9);
  // Below the offset the density is 1.
  SampleColor low = trace(s, {{0.0, 0.5, 0.0}, {0.0, 0.0, 1.0}});
  EXPECT_NEAR(low.g, std::exp(-10.0 / 5.0), 1e-9);
}

TEST(Fog, GroundFogIntegratesAcrossHeights) {
  SceneDesc s = wall_scene(10.0, Color(1.0));
  FogDesc f;
  f.type = 2;
  f.distance = 5.0;
  f.alt = 1.0;
  s.fogs.push_back(f);
  // From y = 0 up to y = 1 over the 10-unit (in z) segment: mean density (atan 1 - 0)/1.
  Vec3 d = glm::normalize(Vec3(0.0, 1.0, 10.0));
  SampleColor c = trace(s, {{0.0, 0.0, 0.0}, d});
  double length = std::sqrt(101.0);
  EXPECT_NEAR(c.g, std::exp(-length * std::atan(1.0) / 5.0), 1e-9);
}

TEST(Fog, NotInsideNonHollowObjects) {
  SceneDesc s = wall_scene(10.0, Color(1.0));
  FogDesc f;
  f.distance = 5.0;
  s.fogs.push_back(f);
  ObjectDesc around;  // the camera sits inside a clear, non-hollow sphere
  MaterialDesc clear;
  clear.pigment = PigmentDesc::solid(Color(1.0), 0.0, 1.0);
  around.shape = SphereDesc{{0.0, 0.0, 0.0}, 20.0};
  around.material = s.add_material(clear);
  s.objects.push_back(around);
  SampleColor c = trace(s, {{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}});
  EXPECT_NEAR(c.g, 1.0, 1e-9);
  s.objects.back().flags.hollow = true;
  c = trace(s, {{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}});
  EXPECT_NEAR(c.g, std::exp(-2.0), 1e-9);
}

float render_one(const SceneDesc& desc) {
  RenderSettings rs;
  rs.width = rs.height = 1;
  rs.threads = 1;
  return render_scene(desc, rs).get(0, 0).g;
}

TEST(WorkingGamma, AssumedGammaDecodesTheWorkingValue) {
  SceneDesc s;
  s.globals.background.rgb = Color(0.5);
  EXPECT_NEAR(render_one(s), 0.5f, 1e-6f);
  s.globals.assumed_gamma = 2.2;
  EXPECT_NEAR(render_one(s), std::pow(0.5, 2.2), 1e-6);
}

TEST(WorkingGamma, LegacyModeWritesWorkingValuesUnencoded) {
  SceneDesc s;
  s.globals.background.rgb = Color(0.5);
  s.globals.gamma_off = true;
  // The film is linear; the value whose sRGB encoding is 0.5.
  EXPECT_NEAR(render_one(s), std::pow((0.5 + 0.055) / 1.055, 2.4), 1e-6);
}

}  // namespace
}  // namespace lucent
