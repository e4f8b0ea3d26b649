// Resolves a POV-Ray 3.7 camera statement (as the modifiers were written) into
// the final CameraDesc vectors, applying them in POV-Ray's fixed 3.5+ order:
// right, direction, angle, up, sky, location, look_at, then the camera's own
// transforms. Used by the reference scene twins and the SDL parser.
#pragma once

#include <optional>

#include "core/base/source_loc.h"
#include "core/math/transform.h"
#include "core/math/types.h"
#include "core/desc/scene_desc.h"

namespace lucent {

// The modifiers of one `camera { ... }` block. Each holds the last value the
// block gave it (POV-Ray keeps the last one); the order they were written in
// does not matter for language version 3.5 and later.
struct PovCameraParams {
  bool orthographic = false;
  Vec3 location{0.0, 0.0, 0.0};
  Vec3 direction{0.0, 0.0, 1.0};
  // `right` and `up` are optional because an orthographic camera resizes them
  // only when neither was given; when absent they are POV-Ray's defaults.
  std::optional<Vec3> right;  // default <1.33, 0, 0>
  std::optional<Vec3> up;     // default <0, 1, 0>
  Vec3 sky{0.0, 1.0, 0.0};
  std::optional<Vec3> look_at;  // none: no re-aiming (POV-Ray's stored look_at is <0,0,1>)
  std::optional<double> angle;  // horizontal field of view in degrees
  // translate/rotate/scale/matrix modifiers, composed in the order written;
  // applied to the resolved vectors last.
  Transform transform;
  SourceLoc loc;
};

// POV-Ray's camera defaults.
inline constexpr double kPovDefaultRightX = 1.33;

// Returns the resolved camera. Throws lucent::Error (at params.loc) on a
// negative angle, an angle of 180 degrees or more, or a look_at equal to the
// location. A look_at straight along the sky keeps the given right vector, as
// POV-Ray does (with a warning there).
CameraDesc resolve_pov_camera(const PovCameraParams& params);

// Convenience for the common `camera { location L right R look_at T angle A }`
// with the default up, sky and direction.
CameraDesc pov_look_at_camera(const Vec3& location, const Vec3& look_at,
                              std::optional<double> angle = std::nullopt,
                              const Vec3& right = Vec3(kPovDefaultRightX, 0.0, 0.0));

}  // namespace lucent
