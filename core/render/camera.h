// Camera rays after POV-Ray 3.7: for film position (fx, fy) in pixels on a
// W x H image, x0 = fx/W - 0.5 and y0 = 0.5 - fy/H (so a pixel centre gives
// POV-Ray's ((x+0.5)/W - 0.5, ((H-1)-(y-0.5))/H - 0.5)), and the direction is
// direction + x0*right + y0*up, normalised. Orthographic cameras move the
// origin by x0*right + y0*up instead and keep the direction.
#pragma once

#include "core/math/ray.h"
#include "core/scene/scene_desc.h"

namespace lucent {

class Camera {
 public:
  Camera(const CameraDesc& d, int width, int height)
      : d_(d), inv_w_(1.0 / width), inv_h_(1.0 / height), forward_(glm::normalize(d.direction)) {}

  Ray ray(double fx, double fy) const {
    double x0 = fx * inv_w_ - 0.5;
    double y0 = 0.5 - fy * inv_h_;
    if (d_.kind == CameraDesc::Kind::Orthographic)
      return {d_.location + x0 * d_.right + y0 * d_.up, forward_};
    return {d_.location, glm::normalize(d_.direction + x0 * d_.right + y0 * d_.up)};
  }

 private:
  CameraDesc d_;
  double inv_w_, inv_h_;
  Vec3 forward_;
};

}  // namespace lucent
