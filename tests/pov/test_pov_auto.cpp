// `--auto` on POV-Ray scenes (core/render/auto_settings.h): each decision is
// checked against a scene built to need it or not, and the settings it
// leaves out must not change the image.
#include <gtest/gtest.h>

#include <string>

#include "core/render/auto_settings.h"
#include "core/render/renderer.h"
#include "core/scene/scene.h"
#include "importers/pov/pov_importer.h"

namespace lucent {
namespace {

SceneDesc load(const std::string& sdl) {
  PovOptions opts;
  opts.image_width = 64;
  opts.image_height = 48;
  opts.warning_sink = [](const PovWarning&) {};
  return load_pov_string(sdl, "auto_test.pov", opts);
}

RenderSettings small() {
  RenderSettings s;
  s.width = 64;
  s.height = 48;
  s.threads = 2;
  return s;
}

const AutoDecision* find(const std::vector<AutoDecision>& ds, const std::string& topic) {
  for (const AutoDecision& d : ds)
    if (d.topic == topic) return &d;
  return nullptr;
}

const char* kMatteScene = R"(
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 } }
sphere { <0, 0.7, 0>, 0.7 pigment { rgb <0.8, 0.3, 0.2> } finish { phong 0.5 } }
)";

TEST(PovAuto, MatteOpaqueSceneNeedsDepthOneAndLosesNothing) {
  SceneDesc d = load(kMatteScene);
  auto scene = Scene::build(d);
  RenderSettings s = small();
  std::vector<AutoDecision> ds = choose_auto_settings(d, *scene, s, {});
  const AutoDecision* depth = find(ds, "recursion depth");
  ASSERT_TRUE(depth);
  EXPECT_EQ(depth->choice, "1") << depth->reason;
  EXPECT_EQ(s.max_depth, 1);
  // The depth limit alone must not change a pixel (antialiasing aside).
  RenderSettings a = small(), b = small();
  b.max_depth = s.max_depth;
  Film fa = render_built(*scene, a);
  Film fb = render_built(*scene, b);
  ASSERT_EQ(fa.pixels().size(), fb.pixels().size());
  for (size_t i = 0; i < fa.pixels().size(); ++i) ASSERT_EQ(fa.pixels()[i], fb.pixels()[i]) << i;
}

TEST(PovAuto, EdgesGetAdaptiveSupersampling) {
  SceneDesc d = load(kMatteScene);
  auto scene = Scene::build(d);
  RenderSettings s = small();
  std::vector<AutoDecision> ds = choose_auto_settings(d, *scene, s, {});
  const AutoDecision* aa = find(ds, "antialiasing");
  ASSERT_TRUE(aa);
  EXPECT_EQ(s.aa.mode, AaSettings::Mode::Adaptive) << aa->reason;
  EXPECT_EQ(s.aa.method, AutoTuning{}.aa_method);
  EXPECT_EQ(s.aa.depth, AutoTuning{}.aa_depth);
  EXPECT_GT(s.aa.threshold, 0.0);
  EXPECT_NE(aa->reason.find("pilot"), std::string::npos);
}

TEST(PovAuto, AFlatViewNeedsNoAntialiasing) {
  // The camera sees only a plane of one colour under ambient light: nothing aliases.
  SceneDesc d = load(R"(
camera { location <0, 1, 0> look_at <0, 0, 0> angle 30 }
plane { y, 0 pigment { rgb <0.2, 0.5, 0.7> } finish { ambient 1 diffuse 0 } }
)");
  auto scene = Scene::build(d);
  RenderSettings s = small();
  s.aa.mode = AaSettings::Mode::Adaptive;  // whatever was there: auto decides
  std::vector<AutoDecision> ds = choose_auto_settings(d, *scene, s, {});
  EXPECT_EQ(s.aa.mode, AaSettings::Mode::None) << find(ds, "antialiasing")->reason;
}

TEST(PovAuto, ReflectionKeepsTheScenesTraceLevel) {
  SceneDesc d = load(R"(
global_settings { max_trace_level 7 }
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb 1 } }
sphere { <0, 0.7, 0>, 0.7 pigment { rgb 0.2 } finish { reflection 0.8 } }
)");
  auto scene = Scene::build(d);
  RenderSettings s = small();
  std::vector<AutoDecision> ds = choose_auto_settings(d, *scene, s, {});
  EXPECT_EQ(s.max_depth, -1);
  EXPECT_EQ(find(ds, "recursion depth")->choice.rfind("7", 0), 0u) << find(ds, "recursion depth")->choice;
}

TEST(PovAuto, GivenSettingsAreKept) {
  SceneDesc d = load(kMatteScene);
  auto scene = Scene::build(d);
  RenderSettings s = small();
  s.aa.mode = AaSettings::Mode::Adaptive;
  s.aa.method = 1;
  s.aa.threshold = 0.25;
  s.max_depth = 4;
  AutoGiven given;
  given.aa = given.max_depth = true;
  std::vector<AutoDecision> ds = choose_auto_settings(d, *scene, s, given);
  EXPECT_EQ(s.aa.method, 1);
  EXPECT_EQ(s.aa.threshold, 0.25);
  EXPECT_EQ(s.max_depth, 4);
  EXPECT_EQ(find(ds, "antialiasing")->choice, "as asked");
  for (const char* topic : {"integrator", "acceleration", "shapes", "passes"})
    EXPECT_TRUE(find(ds, topic)) << topic;
}

}  // namespace
}  // namespace lucent
