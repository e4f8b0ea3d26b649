// POV-Ray 3.7 camera resolution; see pov_camera.h. The steps and their order
// follow POV-Ray's documented 3.5+ camera semantics, re-derived here.
#include "core/desc/pov_camera.h"

#include <cmath>

#include "core/base/error.h"

namespace lucent {

namespace {

// POV-Ray's general-purpose small number for these tests.
constexpr double kCameraEpsilon = 1.0e-10;

double length_of(const Vec3& v) {
  return std::sqrt(glm::dot(v, v));
}

Vec3 normalized(const Vec3& v) {
  double len = length_of(v);
  return len > 0.0 ? v / len : v;
}

bool near_zero(const Vec3& v) {
  return std::fabs(v.x) < kCameraEpsilon && std::fabs(v.y) < kCameraEpsilon &&
         std::fabs(v.z) < kCameraEpsilon;
}

}  // namespace

CameraDesc resolve_pov_camera(const PovCameraParams& params) {
  Vec3 location = params.location;
  Vec3 direction = params.direction;
  Vec3 right = params.right.value_or(Vec3(kPovDefaultRightX, 0.0, 0.0));
  Vec3 up = params.up.value_or(Vec3(0.0, 1.0, 0.0));
  const Vec3& sky = params.sky;
  // The look_at POV-Ray keeps when none is given (used only by orthographic sizing).
  Vec3 look_at = params.look_at.value_or(Vec3(0.0, 0.0, 1.0));

  // `angle`: |direction| becomes the distance at which `right` spans the angle.
  if (params.angle) {
    double angle = *params.angle;
    if (angle < 0.0) throw Error(params.loc, "Negative viewing angle.");
    if (angle >= 180.0)
      throw Error(params.loc, "Viewing angle has to be smaller than 180 degrees.");
    if (angle > 0.0) {
      double half_tan = std::tan(radians(angle) * 0.5);
      direction = normalized(direction) * (length_of(right) / half_tan / 2.0);
    }
  }

  // `look_at`: re-aim the frame about `sky`, keeping the three lengths and the
  // handedness of the (up, direction, right) frame as it was before.
  if (params.look_at) {
    double direction_length = length_of(direction);
    double up_length = length_of(up);
    double right_length = length_of(right);
    double handedness = glm::dot(glm::cross(up, direction), right);

    Vec3 to_target = look_at - location;
    if (glm::dot(to_target, to_target) < kCameraEpsilon)
      throw Error(params.loc, "Camera location and look_at point must be different.");
    direction = normalized(to_target);

    Vec3 new_right = glm::cross(sky, direction);
    // Looking straight along the sky: keep the right vector already there.
    if (!near_zero(new_right)) right = new_right;
    right = normalized(right);
    up = glm::cross(direction, right);
    direction *= direction_length;
    right *= handedness > 0.0 ? right_length : -right_length;
    up *= up_length;
  }

  // An orthographic camera frames the same area as the perspective one would
  // at the look_at distance, unless right/up were given without an angle.
  if (params.orthographic) {
    bool had_up = params.up.has_value();
    bool had_right = params.right.has_value();
    if ((!had_up && !had_right) || params.angle) {
      double k1 = length_of(look_at - location);
      double k2 = length_of(direction);
      if (k1 > kCameraEpsilon && k2 > kCameraEpsilon) {
        right *= k1 / k2;
        up *= k1 / k2;
      }
    }
  }

  CameraDesc cam;
  cam.kind = params.orthographic ? CameraDesc::Kind::Orthographic : CameraDesc::Kind::Perspective;
  cam.location = params.transform.point(location);
  cam.direction = params.transform.vector(direction);
  cam.up = params.transform.vector(up);
  cam.right = params.transform.vector(right);
  cam.loc = params.loc;
  return cam;
}

CameraDesc pov_look_at_camera(const Vec3& location, const Vec3& look_at,
                              std::optional<double> angle, const Vec3& right) {
  PovCameraParams p;
  p.location = location;
  p.look_at = look_at;
  p.angle = angle;
  p.right = right;
  return resolve_pov_camera(p);
}

}  // namespace lucent
