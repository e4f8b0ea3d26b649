// A NaN or infinity that reaches the renderer (a numerical failure the input
// checks did not catch; here a light of 1e300 or DBL_MAX, finite and so
// accepted by the builder, whose products overflow) must not poison the image
// silently: the
// Whitted renderer makes such pixels black and counts them
// (RenderStats::bad_pixels), the path tracer drops such samples and counts
// them (RenderStats::bad_samples), and every pixel of the result is finite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/render/renderer.h"
#include "apps/demo_scene.h"

namespace lucent {
namespace {

RenderSettings small(IntegratorKind kind) {
  RenderSettings s;
  s.width = 32;
  s.height = 24;
  s.threads = 2;
  s.integrator = kind;
  s.spp = 4;
  return s;
}

SceneDesc demo_with_light(double value) {
  SceneDesc d = make_demo_scene();
  EXPECT_FALSE(d.lights.empty());
  for (LightDesc& l : d.lights) l.color = Color(value);
  return d;
}

size_t non_finite_pixels(const Film& f) {
  size_t n = 0;
  for (const glm::vec4& p : f.pixels())
    if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b) || !std::isfinite(p.a)) ++n;
  return n;
}

TEST(NonFinitePixels, WhittedMakesThemBlackAndCountsThem) {
  RenderStats clean;
  Film ok = render_scene(demo_with_light(1.0), small(IntegratorKind::Whitted), &clean);
  EXPECT_EQ(clean.bad_pixels, 0u);
  EXPECT_EQ(non_finite_pixels(ok), 0u);

  for (double bad : {1e300, std::numeric_limits<double>::max()}) {
    RenderStats st;
    Film f = render_scene(demo_with_light(bad), small(IntegratorKind::Whitted), &st);
    EXPECT_GT(st.bad_pixels, 0u) << bad;
    std::printf("light %g: %llu bad pixels\n", bad, (unsigned long long)st.bad_pixels);
    EXPECT_EQ(non_finite_pixels(f), 0u) << bad;
    size_t black = 0;
    for (const glm::vec4& p : f.pixels())
      if (p.r == 0.0f && p.g == 0.0f && p.b == 0.0f) ++black;
    EXPECT_GE(black, st.bad_pixels) << bad;
  }
}

// A physically based scene: a grey floor under a square lamp (an emissive
// glTF-style material of `strength`), seen from above.
SceneDesc lamp_over_floor(double strength) {
  SceneDesc d;
  auto grey = std::make_shared<PbrMaterialDesc>();
  grey->base_color = Vec4(0.5, 0.5, 0.5, 1.0);
  grey->roughness = 1.0;
  auto lamp = std::make_shared<PbrMaterialDesc>(*grey);
  lamp->base_color = Vec4(0.0, 0.0, 0.0, 1.0);
  lamp->emissive = Color(1.0);
  lamp->emissive_strength = strength;
  lamp->double_sided = true;
  MaterialDesc floor_m, lamp_m;
  floor_m.pbr = grey;
  lamp_m.pbr = lamp;
  ObjectDesc floor;
  floor.shape = PlaneDesc{Vec3(0, 1, 0), 0.0};
  floor.material = d.add_material(floor_m);
  d.objects.push_back(floor);
  MeshDesc square;
  square.positions = {{-0.5, 2, -0.5}, {0.5, 2, -0.5}, {0.5, 2, 0.5}, {-0.5, 2, 0.5}};
  square.indices = {0, 1, 2, 0, 2, 3};
  d.meshes.push_back(square);
  ObjectDesc light;
  light.shape = MeshRefDesc{0};
  light.material = d.add_material(lamp_m);
  d.objects.push_back(light);
  d.camera.location = Vec3(0, 1, -3);  // looking along +z: the lamp above, the floor below
  return d;
}

TEST(NonFinitePixels, PathTracerDropsTheSamplesAndCountsThem) {
  RenderStats clean;
  Film ok = render_scene(lamp_over_floor(10.0), small(IntegratorKind::Path), &clean);
  EXPECT_EQ(clean.bad_samples, 0u);
  EXPECT_EQ(clean.bad_pixels, 0u);
  EXPECT_EQ(non_finite_pixels(ok), 0u);

  for (double bad : {1e300, std::numeric_limits<double>::max()}) {
    RenderStats st;
    Film f = render_scene(lamp_over_floor(bad), small(IntegratorKind::Path), &st);
    std::printf("lamp %g: %llu bad samples, %llu bad pixels\n", bad,
                (unsigned long long)st.bad_samples, (unsigned long long)st.bad_pixels);
    // 1e300 overflows only the film's floats (bad pixels); DBL_MAX already
    // overflows the doubles of a sample (bad samples, dropped).
    EXPECT_GT(st.bad_pixels, 0u) << bad;
    if (bad == std::numeric_limits<double>::max()) EXPECT_GT(st.bad_samples, 0u);
    EXPECT_EQ(non_finite_pixels(f), 0u) << bad;
  }
}

}  // namespace
}  // namespace lucent
