// The C ABI's camera conversion (capi_camera.cpp) checked against Blender's
// rules: the sensor fit (AUTO: sensor_width spans the larger dimension),
// yfov, orthographic scale, lens shift in units of the fitted dimension
// turned into CameraDesc's film-width/height units, and validation.
#include <gtest/gtest.h>

#include <cmath>

#include "capi/capi_internal.h"

namespace {

using lucent::CameraDesc;

LucentCamera base(float aspect) {
  LucentCamera c;
  lucent_camera_init(&c);
  c.aspect = aspect;
  return c;
}

TEST(CApiCameraMath, SensorFitFollowsBlender) {
  // Blender's default: 50 mm lens, 36 mm sensor. Landscape: 36 mm spans the width.
  LucentCamera c = base(2.0f);
  CameraDesc d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(glm::length(d.right), 36.0 / 50.0, 1e-6);
  EXPECT_NEAR(glm::length(d.up), 18.0 / 50.0, 1e-6);
  EXPECT_NEAR(d.direction.z, -1.0, 1e-12);
  EXPECT_GT(d.right.x, 0.0);
  EXPECT_GT(d.up.y, 0.0);
  // Portrait under AUTO: 36 mm spans the height.
  c = base(0.5f);
  d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(glm::length(d.up), 36.0 / 50.0, 1e-6);
  EXPECT_NEAR(glm::length(d.right), 18.0 / 50.0, 1e-6);
  // HORIZONTAL in portrait: the width still gets 36 mm.
  c.sensor_fit = LUCENT_SENSOR_FIT_HORIZONTAL;
  d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(glm::length(d.right), 36.0 / 50.0, 1e-6);
  EXPECT_NEAR(glm::length(d.up), 72.0 / 50.0, 1e-6);
  // VERTICAL uses sensor_height for the height.
  c = base(1.5f);
  c.sensor_fit = LUCENT_SENSOR_FIT_VERTICAL;
  c.sensor_height = 24.0f;
  d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(glm::length(d.up), 24.0 / 50.0, 1e-6);
  EXPECT_NEAR(glm::length(d.right), 36.0 / 50.0, 1e-6);
  // 1920 x 1080 with the defaults: Blender's horizontal fov of 39.6 degrees.
  c = base(1920.0f / 1080.0f);
  d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(2.0 * std::atan(glm::length(d.right) / 2.0) * 180.0 / M_PI, 39.5978, 1e-3);
  // yfov wins over the lens.
  c.yfov = 0.8f;
  d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(glm::length(d.up), 2.0 * std::tan(0.4), 1e-6);
  EXPECT_NEAR(glm::length(d.right), 2.0 * std::tan(0.4) * 1920.0 / 1080.0, 1e-5);
}

TEST(CApiCameraMath, OrthographicScaleSpansTheFittedDimension) {
  LucentCamera c = base(2.0f);
  c.kind = LUCENT_CAMERA_ORTHOGRAPHIC;
  c.ortho_scale = 6.0f;
  CameraDesc d = lucent::capi::camera_desc(c);
  EXPECT_EQ(d.kind, CameraDesc::Kind::Orthographic);
  EXPECT_NEAR(glm::length(d.right), 6.0, 1e-6);
  EXPECT_NEAR(glm::length(d.up), 3.0, 1e-6);
  c.aspect = 0.5f;
  d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(glm::length(d.up), 6.0, 1e-6);
  EXPECT_NEAR(glm::length(d.right), 3.0, 1e-6);
  c.aperture_radius = 0.5f;
  EXPECT_EQ(lucent::capi::camera_desc(c).aperture_radius, 0.0) << "no depth of field for parallel rays";
}

TEST(CApiCameraMath, ShiftIsInUnitsOfTheLargerDimension) {
  LucentCamera c = base(2.0f);
  c.shift_x = 0.1f;
  c.shift_y = 0.1f;
  CameraDesc d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(d.shift.x, 0.1, 1e-6);  // width is the larger: film widths as they are
  EXPECT_NEAR(d.shift.y, 0.2, 1e-6);  // one width is two heights
  c.aspect = 0.5f;
  d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(d.shift.x, 0.2, 1e-6);
  EXPECT_NEAR(d.shift.y, 0.1, 1e-6);
  // An explicit fit: the unit is the fitted dimension (Blender's viewfac).
  c.sensor_fit = LUCENT_SENSOR_FIT_HORIZONTAL;
  d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(d.shift.x, 0.1, 1e-6);
  EXPECT_NEAR(d.shift.y, 0.05, 1e-6);
}

TEST(CApiCameraMath, ClipAndThinLensAreCopied) {
  LucentCamera c = base(1.0f);
  c.clip_start = 0.1f;
  c.clip_end = 100.0f;
  c.aperture_radius = 0.05f;
  c.focus_distance = 3.0f;
  CameraDesc d = lucent::capi::camera_desc(c);
  EXPECT_NEAR(d.clip_start, 0.1, 1e-7);
  EXPECT_NEAR(d.clip_end, 100.0, 1e-7);
  EXPECT_NEAR(d.aperture_radius, 0.05, 1e-7);
  EXPECT_NEAR(d.focus_distance, 3.0, 1e-7);
  c = base(1.0f);
  EXPECT_TRUE(std::isinf(lucent::capi::camera_desc(c).clip_end));
}

TEST(CApiCameraMath, BadCamerasAreRefused) {
  EXPECT_EQ(lucent::capi::check_camera(nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  LucentCamera ok = base(1.0f);
  EXPECT_EQ(lucent::capi::check_camera(&ok), LUCENT_OK);
  for (auto bad : {+[](LucentCamera& c) { c.struct_size = 4; }, +[](LucentCamera& c) { c.kind = 2; },
                   +[](LucentCamera& c) { c.sensor_fit = -1; }, +[](LucentCamera& c) { c.position[1] = NAN; },
                   +[](LucentCamera& c) { c.forward[2] = 0; }, +[](LucentCamera& c) { c.up[1] = 0, c.up[2] = 1; },
                   +[](LucentCamera& c) { c.aspect = 0; }, +[](LucentCamera& c) { c.yfov = 3.2f; },
                   +[](LucentCamera& c) { c.yfov = -0.1f; }, +[](LucentCamera& c) { c.focal_length = 0; },
                   +[](LucentCamera& c) { c.sensor_width = INFINITY; },
                   +[](LucentCamera& c) { c.kind = 1, c.ortho_scale = 0; },
                   +[](LucentCamera& c) { c.clip_start = -1; }, +[](LucentCamera& c) { c.clip_end = 0; },
                   +[](LucentCamera& c) { c.clip_end = NAN; }, +[](LucentCamera& c) { c.aperture_radius = -1; },
                   +[](LucentCamera& c) { c.aperture_radius = 0.1f, c.focus_distance = 0; },
                   +[](LucentCamera& c) { c.shift_x = NAN; }}) {
    LucentCamera c = ok;
    bad(c);
    EXPECT_EQ(lucent::capi::check_camera(&c), LUCENT_ERROR_INVALID_ARGUMENT);
  }
}

}  // namespace
