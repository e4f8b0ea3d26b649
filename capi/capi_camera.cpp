// The C ABI's camera: LucentCamera (Blender's camera model: lens and sensor
// with sensor fit, or a vertical field of view; orthographic scale; lens
// shift; clipping; thin lens) turned into the core's CameraDesc.
//
// Film size at distance 1 (perspective) or in world units (orthographic):
// the fitted dimension is sensor / focal_length (resp. ortho_scale) and the
// other one follows from the aspect. AUTO fits sensor_width to the larger
// image dimension, HORIZONTAL fits sensor_width to the width, VERTICAL
// sensor_height to the height (Blender's BKE_camera_sensor_fit). Blender's
// lens shift is in units of that fitted dimension (for AUTO: the larger
// one); CameraDesc::shift is in units of the film's own width and height.
#include <cmath>

#include "capi/capi_internal.h"

namespace {

using lucent::capi::fail;
using lucent::capi::finite;
using lucent::capi::vec3;
using lucent::capi::in;
using lucent::capi::kBad;
using lucent::Vec3;

// Checks `c` (read as this library's LucentCamera); returns LUCENT_OK or an
// error with a message naming the field.
LucentStatus check(const LucentCamera& c) {
  if (!in(c.kind, 0, 1)) return fail(kBad, "camera.kind must be 0 (perspective) or 1 (orthographic)");
  if (!in(c.sensor_fit, 0, 2)) return fail(kBad, "camera.sensor_fit must be 0, 1 or 2");
  std::string bad = lucent::capi::not_finite(
      "camera", {{"position", c.position, 3}, {"forward", c.forward, 3}, {"up", c.up, 3}, {"aspect", &c.aspect},
                 {"yfov", &c.yfov}, {"focal_length", &c.focal_length}, {"sensor_width", &c.sensor_width},
                 {"sensor_height", &c.sensor_height}, {"ortho_scale", &c.ortho_scale}, {"shift_x", &c.shift_x},
                 {"shift_y", &c.shift_y}, {"clip_start", &c.clip_start}, {"aperture_radius", &c.aperture_radius},
                 {"focus_distance", &c.focus_distance}});
  if (!bad.empty()) return fail(kBad, bad + " (only clip_end may be +infinity)");
  if (std::isnan(c.clip_end)) return fail(kBad, "camera.clip_end is NaN");
  if (!(c.aspect > 0.0f)) return fail(kBad, "camera.aspect must be > 0");
  Vec3 f = vec3(c.forward), u = vec3(c.up);
  if (!(glm::length(f) > 0.0) || !(glm::length(glm::cross(f, u)) > 1e-12 * glm::length(f) * glm::length(u)))
    return fail(kBad, "camera.forward must be non-zero and not parallel to camera.up");
  if (c.kind == LUCENT_CAMERA_PERSPECTIVE) {
    if (c.yfov != 0.0f) {
      if (!(c.yfov > 0.0f && c.yfov < 3.1415f)) return fail(kBad, "camera.yfov must be in (0, pi) or 0");
    } else {
      if (!(c.focal_length > 0.0f)) return fail(kBad, "camera.focal_length must be > 0 (or set yfov)");
      if (!(c.sensor_width > 0.0f)) return fail(kBad, "camera.sensor_width must be > 0");
      if (c.sensor_fit == LUCENT_SENSOR_FIT_VERTICAL && !(c.sensor_height > 0.0f))
        return fail(kBad, "camera.sensor_height must be > 0 for the vertical sensor fit");
    }
  } else if (!(c.ortho_scale > 0.0f)) {
    return fail(kBad, "camera.ortho_scale must be > 0");
  }
  if (c.clip_start < 0.0f || !(c.clip_end > c.clip_start))
    return fail(kBad, "camera clipping needs 0 <= clip_start < clip_end");
  if (c.aperture_radius < 0.0f) return fail(kBad, "camera.aperture_radius must not be negative");
  if (c.aperture_radius > 0.0f && !(c.focus_distance > 0.0f))
    return fail(kBad, "camera.focus_distance must be > 0 with an aperture");
  return LUCENT_OK;
}

}  // namespace

namespace lucent::capi {

// Turns a checked LucentCamera into a CameraDesc.
CameraDesc camera_desc(const LucentCamera& c) {
  Vec3 f = glm::normalize(vec3(c.forward));
  Vec3 right = glm::normalize(glm::cross(f, vec3(c.up)));
  Vec3 up = glm::cross(right, f);
  const double aspect = c.aspect;
  // Which dimension the sensor (or ortho scale) spans: true = the width.
  bool fit_width = c.sensor_fit == LUCENT_SENSOR_FIT_HORIZONTAL ||
                   (c.sensor_fit == LUCENT_SENSOR_FIT_AUTO && aspect >= 1.0);
  double fitted;  // the film's extent along the fitted dimension
  if (c.kind == LUCENT_CAMERA_ORTHOGRAPHIC) {
    fitted = c.ortho_scale;
  } else if (c.yfov != 0.0f) {
    fit_width = false;
    fitted = 2.0 * std::tan(double(c.yfov) * 0.5);
  } else {
    double sensor = c.sensor_fit == LUCENT_SENSOR_FIT_VERTICAL ? c.sensor_height : c.sensor_width;
    fitted = sensor / double(c.focal_length);
  }
  double w = fit_width ? fitted : fitted * aspect;
  double h = fit_width ? fitted / aspect : fitted;
  // Blender's shift is in units of the fitted dimension (yfov: the larger one).
  double shift_unit = c.yfov != 0.0f && c.kind == LUCENT_CAMERA_PERSPECTIVE ? std::max(w, h) : fitted;
  CameraDesc d;
  d.kind = c.kind == LUCENT_CAMERA_ORTHOGRAPHIC ? CameraDesc::Kind::Orthographic : CameraDesc::Kind::Perspective;
  d.location = vec3(c.position);
  d.direction = f;
  d.right = right * w;
  d.up = up * h;
  d.shift = Vec2(double(c.shift_x) * shift_unit / w, double(c.shift_y) * shift_unit / h);
  d.clip_start = c.clip_start;
  d.clip_end = std::isinf(c.clip_end) ? kInfinity : double(c.clip_end);
  d.aperture_radius = c.kind == LUCENT_CAMERA_PERSPECTIVE ? double(c.aperture_radius) : 0.0;
  d.focus_distance = c.focus_distance > 0.0f ? double(c.focus_distance) : 1.0;
  return d;
}

LucentStatus check_camera(const LucentCamera* c, LucentCamera* copy) {
  LucentCamera local;
  if (std::string bad = copy_in(c, local, "camera"); !bad.empty()) return fail(kBad, bad);
  if (LucentStatus st = check(local); st != LUCENT_OK) return st;
  if (copy) *copy = local;
  return LUCENT_OK;
}

void fill_defaults(LucentCamera& c) {
  c = LucentCamera{};
  c.struct_size = sizeof(LucentCamera);
  c.kind = LUCENT_CAMERA_PERSPECTIVE;
  c.forward[2] = -1.0f;
  c.up[1] = 1.0f;
  c.aspect = 4.0f / 3.0f;
  c.yfov = 0.0f;
  c.focal_length = 50.0f;
  c.sensor_width = 36.0f;
  c.sensor_height = 24.0f;
  c.sensor_fit = LUCENT_SENSOR_FIT_AUTO;
  c.ortho_scale = 6.0f;  // Blender's default
  c.clip_start = 0.0f;
  c.clip_end = INFINITY;
  c.aperture_radius = 0.0f;
  c.focus_distance = 10.0f;
}

}  // namespace lucent::capi

extern "C" {

LucentStatus lucent_camera_defaults(LucentCamera* c, uint32_t size) {
  return lucent::capi::defaults_into(c, size, "camera");
}

// The 0.2 entry point (callers built against 0.2 fill a 0.2 camera).
LucentStatus lucent_camera_init(LucentCamera* c) { return lucent_camera_defaults(c, LUCENT_CAMERA_SIZE_0_2); }

}  // extern "C"
