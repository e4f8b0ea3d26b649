// Stability suite, grazing rays in an image (issue 6, "where methods fail"):
// tests/stability/scenes/horizon.pov on Lucent and on POV-Ray, a ground
// sphere of radius 1e7 seen to the horizon from 1 and from 0.01 above it, and
// a sphere of radius 1e-3 1e6 away through a camera 5e-9 wide. The expected
// image comes from a __float128 tracer on the camera rays that Lucent's own
// Camera makes (core/render/camera.h, POV-Ray's mapping): each pixel is sky,
// lit ground (the light is overhead; nothing shadows it) or far sphere.
// Figure: pixels of the wrong class (acne on the ground shows as unlit
// ground; a lost or a phantom far sphere as sky or red), out of w*h, not
// counting pixels whose ray is tangent to a sphere within 1e-9 of its radius.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/render/camera.h"
#include "tests/stability/high_precision.h"
#include "tests/stability/sdl_cases.h"

namespace lucent {
namespace {

using stability::Real;

constexpr int kWidth = 160, kHeight = 120;
enum Class { kSky = 0, kGround = 1, kSphere = 2, kOther = 3 };

// The sphere reference (high_precision.h, __float128) for a camera ray.
Real hit_sphere(const Ray& ray, const Vec3& c, double r, Real& margin) {
  const double o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  const double d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
  const double cc[3] = {c.x, c.y, c.z};
  return stability::sphere_reference(o, d, cc, r, margin);
}

Class classify(const Image& img, size_t i) {
  float r = stability::channel(img, i, 0), g = stability::channel(img, i, 1), b = stability::channel(img, i, 2);
  if (std::max(r, std::max(g, b)) < 0.02f) return kSky;
  if (g > 0.7f && r < 0.2f && b < 0.2f) return kGround;
  if (r > 0.5f && g < 0.2f && b < 0.2f) return kSphere;
  return kOther;
}

struct Expected {
  std::vector<int> cls;  // -1: tangent within rounding, not counted
  long counted = 0;
};

Expected expected_image(const std::string& sdl, const std::string& tag, double eye) {
  SceneDesc desc = stability::load_sdl(sdl, tag, kWidth, kHeight);
  Camera camera(desc.camera, kWidth, kHeight);
  const Vec3 ground_c(0.0, -1e7, 0.0), far_c(0.0, eye + 2000.0, 1e6);
  Expected e;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      Ray ray = camera.ray(x + 0.5, y + 0.5);
      Real m1, m2;
      Real t1 = hit_sphere(ray, ground_c, 1e7, m1), t2 = hit_sphere(ray, far_c, 1e-3, m2);
      int c = kSky;
      if (!std::isnan(double(t1)) && (std::isnan(double(t2)) || t1 < t2)) c = kGround;
      else if (!std::isnan(double(t2))) c = kSphere;
      if (m1 < 1e-9 || m2 < 1e-9) c = -1;
      e.cls.push_back(c);
      if (c >= 0) ++e.counted;
    }
  return e;
}

long wrong_pixels(const Image& img, const Expected& e, long counts[4]) {
  long wrong = 0;
  for (size_t i = 0; i < img.pixel_count(); ++i) {
    if (e.cls[i] < 0) continue;
    Class c = classify(img, i);
    ++counts[c];
    if (c != e.cls[i]) ++wrong;
  }
  return wrong;
}

struct View {
  const char* id;
  int view;
  double eye;
  long lucent_bound;
};

class StabilityHorizon : public ::testing::TestWithParam<View> {};

TEST_P(StabilityHorizon, PixelsMatchTheHighPrecisionTracer) {
  const View& v = GetParam();
  char head[128];
  std::snprintf(head, sizeof head, "#declare H = %.17g;\n#declare VIEW = %d;\n", v.eye, v.view);
  std::string sdl = head + stability::scene_text("horizon");
  std::string tag = std::string("horizon_") + v.id;
  Expected e = expected_image(sdl, tag, v.eye);
  long want[4] = {0, 0, 0, 0};
  for (int c : e.cls)
    if (c >= 0) ++want[c];
  Image lucent = stability::render_lucent(sdl, tag, kWidth, kHeight);
  long got[4] = {0, 0, 0, 0};
  long lucent_wrong = wrong_pixels(lucent, e, got);
  std::optional<double> povray_wrong;
  long pov_got[4] = {0, 0, 0, 0};
  if (auto pov = stability::render_povray(sdl, tag, kWidth, kHeight))
    povray_wrong = double(wrong_pixels(*pov, e, pov_got));
  std::printf("FIGURE horizon %s: expected sky/ground/sphere %ld/%ld/%ld of %ld counted; Lucent %ld wrong "
              "(%ld/%ld/%ld/%ld other), POV-Ray %s wrong (%ld/%ld/%ld/%ld other)\n",
              v.id, want[0], want[1], want[2], e.counted, lucent_wrong, got[0], got[1], got[2], got[3],
              povray_wrong ? std::to_string(long(*povray_wrong)).c_str() : "(not run)", pov_got[0], pov_got[1],
              pov_got[2], pov_got[3]);
  EXPECT_GT(want[v.view == 1 ? kGround : kSphere], e.counted / 4) << "the scene must show what it tests";
  EXPECT_LE(lucent_wrong, v.lucent_bound) << v.id;
  char title[96];
  std::snprintf(title, sizeof title, "Ground sphere of radius 1e7 to the horizon, eye %g above", v.eye);
  stability::record_figure({tag, "grazing",
                            v.view == 1 ? std::string(title) : std::string("Sphere of radius 1e-3 at 1e6, field of view 5e-9"),
                            "pixels of the wrong class against a __float128 tracer", "pixels", double(lucent_wrong),
                            povray_wrong, double(v.lucent_bound), double(e.counted),
                            "classes: sky, lit ground, far sphere; rays tangent within 1e-9 r not counted"});
}

INSTANTIATE_TEST_SUITE_P(Views, StabilityHorizon,
                         ::testing::Values(View{"ground_eye_1", 1, 1.0, 0}, View{"ground_eye_0_01", 1, 0.01, 0},
                                           View{"far_small_sphere", 2, 1.0, 0}),
                         [](const auto& info) { return std::string(info.param.id); });

}  // namespace
}  // namespace lucent
