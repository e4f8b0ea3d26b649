// Robustness of spawned rays without a scene-dependent epsilon: the demo scene
// (mirror, glass, checker floor, shadows) scaled by 1e-4 and by 1e4, and
// translated 1e5 from the origin, must render like the original. Acne or
// light leaking from self-intersection would show as scattered wrong pixels.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/render/renderer.h"
#include "apps/demo_scene.h"

namespace lucent {
namespace {

// The same scene seen through a similarity transform (uniform scale s, then
// translation t) applied to everything: camera, lights, objects and textures.
SceneDesc transformed(SceneDesc d, double s, const Vec3& t) {
  Transform x = Transform::scale(Vec3(s)).then(Transform::translate(t));
  d.camera.location = x.point(d.camera.location);
  d.camera.direction *= s;
  d.camera.right *= s;
  d.camera.up *= s;
  for (LightDesc& l : d.lights) {
    l.position = x.point(l.position);
    l.point_at = x.point(l.point_at);
    l.fade_distance *= s;
  }
  for (ObjectDesc& o : d.objects) o.transform = o.transform.then(x);
  for (MaterialDesc& m : d.materials) {
    m.pigment.transform = m.pigment.transform.then(x);
    m.interior.fade_distance *= s;
  }
  return d;
}

// Fraction of pixels whose colour differs by more than `tol` in any channel.
double fraction_differing(const Film& a, const Film& b, float tol) {
  size_t bad = 0;
  for (size_t i = 0; i < a.pixels().size(); ++i) {
    glm::vec4 d = glm::abs(a.pixels()[i] - b.pixels()[i]);
    if (std::max(d.r, std::max(d.g, d.b)) > tol) ++bad;
  }
  return double(bad) / double(a.pixels().size());
}

Film render(const SceneDesc& d) {
  RenderSettings s;
  s.width = 160;
  s.height = 120;
  return render_scene(d, s);
}

class ScaleInvariance : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(ScaleInvariance, DemoSceneRendersTheSame) {
  auto [scale, offset] = GetParam();
  Film base = render(make_demo_scene());
  Film moved = render(transformed(make_demo_scene(), scale, Vec3(offset, 0.5 * offset, -offset)));
  // Pixels may differ only where rounding decides an edge: far below 0.5%.
  double frac = fraction_differing(base, moved, 2.0f / 255.0f);
  RecordProperty("fraction_differing", std::to_string(frac));
  std::printf("scale %g offset %g: %.5f of pixels differ\n", scale, offset, frac);
  EXPECT_LT(frac, 0.002) << "scale " << scale << ", offset " << offset;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ScaleInvariance,
                         ::testing::Values(std::make_pair(1e-4, 0.0), std::make_pair(1e4, 0.0),
                                           std::make_pair(1.0, 1e5), std::make_pair(1e-4, 1.0)));

}  // namespace
}  // namespace lucent
