// The seed's worked exercise (DIGEST.md section 5), rebuilt as a scene: a
// shadowed opaque mirror c whose reflection escapes, seen in the mirror of a
// transparent surface a. With light 1.0, ambient 0.3 and background 0.4 the
// integrator must give I_local(c) = 0.06, I(c) = 0.26 and a contribution of
// K_r I(c) = 0.078 to I(a), to rounding error.
#include <gtest/gtest.h>

#include "core/render/whitted.h"
#include "core/scene/scene.h"

namespace lucent {
namespace {

constexpr double kSqrt1_2 = 0.70710678118654752440;

struct Exercise {
  bool with_c = true;
  bool a_reflects = true;
  bool c_reflects = true;
};

SceneDesc exercise_scene(const Exercise& e) {
  SceneDesc s;
  s.globals.background.rgb = Color(0.4);
  s.globals.ambient_light = Color(0.3);
  LightDesc light;  // below everything, behind an opaque blocker
  light.position = {2.5, -50.0, 5.0};
  light.color = Color(1.0);
  s.lights.push_back(light);

  MaterialDesc a;  // k_a 0.2, k_d 0.2, k_s = k_r = 0.3, k_t = 0.3, m = 2
  a.pigment = PigmentDesc::solid(Color(1.0), 0.0, 0.3);
  a.finish.ambient = Color(0.2);
  a.finish.diffuse = 0.2;
  a.finish.phong = 0.3;
  a.finish.phong_size = 2.0;
  if (e.a_reflects) a.finish.reflection_min = a.finish.reflection_max = Color(0.3);
  MaterialDesc c;  // k_a 0.2, k_d 0.3, k_s = k_r = 0.5, opaque
  c.pigment = PigmentDesc::solid(Color(1.0));
  c.finish.ambient = Color(0.2);
  c.finish.diffuse = 0.3;
  c.finish.phong = 0.5;
  if (e.c_reflects) c.finish.reflection_min = c.finish.reflection_max = Color(0.5);
  MaterialDesc blocker;
  blocker.pigment = PigmentDesc::solid(Color(0.0));
  blocker.finish.ambient = Color(0.0);
  blocker.finish.diffuse = 0.0;
  int ma = s.add_material(a), mc = s.add_material(c), mb = s.add_material(blocker);

  // a at (0, 0, 5) turns the camera's +z ray into +x.
  ObjectDesc oa;
  oa.shape = DiscDesc{{0.0, 0.0, 5.0}, {kSqrt1_2, 0.0, -kSqrt1_2}, 1.0, 0.0};
  oa.material = ma;
  s.objects.push_back(oa);
  // c at (5, 0, 5) turns +x into +y, which leaves the scene.
  if (e.with_c) {
    ObjectDesc oc;
    oc.shape = DiscDesc{{5.0, 0.0, 5.0}, {-kSqrt1_2, kSqrt1_2, 0.0}, 1.0, 0.0};
    oc.material = mc;
    s.objects.push_back(oc);
  }
  ObjectDesc ob;  // hides the light from both a and c
  ob.shape = BoxDesc{{-20.0, -11.0, -20.0}, {20.0, -10.0, 30.0}};
  ob.material = mb;
  s.objects.push_back(ob);
  return s;
}

double trace_value(const SceneDesc& desc, const Ray& ray) {
  auto scene = Scene::build(desc);
  WhittedIntegrator integrator(*scene, 0);
  RayCounters counters;
  SampleColor c = integrator.trace_camera(ray, counters);
  EXPECT_DOUBLE_EQ(c.r, c.g);  // monochrome
  EXPECT_DOUBLE_EQ(c.g, c.b);
  return c.r;
}

TEST(WhittedExercise, SurfaceCLocalIsAmbientOnly) {
  // A ray that meets c directly, as a's reflected ray does, with c's mirror off.
  Exercise e;
  e.c_reflects = false;
  double v = trace_value(exercise_scene(e), {{0.5, 0.0, 5.0}, {1.0, 0.0, 0.0}});
  EXPECT_NEAR(v, 0.06, 1e-12);  // k_a I_a = 0.2 x 0.3
}

TEST(WhittedExercise, SurfaceCWithEscapingReflection) {
  double v = trace_value(exercise_scene({}), {{0.5, 0.0, 5.0}, {1.0, 0.0, 0.0}});
  EXPECT_NEAR(v, 0.26, 1e-12);  // 0.06 + 0.5 x 0.4
}

TEST(WhittedExercise, SurfaceAReceivesKrTimesIc) {
  Ray camera{{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};
  Exercise no_mirror;
  no_mirror.a_reflects = false;
  double without = trace_value(exercise_scene(no_mirror), camera);
  double with = trace_value(exercise_scene({}), camera);
  EXPECT_NEAR(with - without, 0.078, 1e-12);  // K_r I(c) = 0.3 x 0.26
  // The rest of I(a), with POV-Ray semantics: ambient scaled by the opacity
  // (0.2 x 0.3 x 0.7) plus the transmitted background (0.3 x 0.4).
  EXPECT_NEAR(without, 0.042 + 0.12, 1e-12);
  EXPECT_NEAR(with, 0.24, 1e-12);
}

TEST(WhittedExercise, WithoutCTheReflectionSeesTheBackground) {
  Exercise e;
  e.with_c = false;
  double v = trace_value(exercise_scene(e), {{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}});
  EXPECT_NEAR(v, 0.042 + 0.12 + 0.3 * 0.4, 1e-12);
}

}  // namespace
}  // namespace lucent
