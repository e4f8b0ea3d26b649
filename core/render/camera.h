// Camera rays after POV-Ray 3.7: for film position (fx, fy) in pixels on a
// W x H image, x0 = fx/W - 0.5 and y0 = 0.5 - fy/H (so a pixel centre gives
// POV-Ray's ((x+0.5)/W - 0.5, ((H-1)-(y-0.5))/H - 0.5)), and the direction is
// direction + x0*right + y0*up, normalised. Orthographic cameras move the
// origin by x0*right + y0*up instead and keep the direction.
//
// Beyond POV-Ray (the C ABI's Blender camera, CameraDesc):
// - shift: x0 += shift.x, y0 += shift.y (a shift of 0.1 moves the picture
//   0.1 W to the left or 0.1 H down);
// - clipping: by planes perpendicular to the forward axis, as Blender and
//   Cycles clip: the ray starts where it crosses the plane clip_start ahead
//   and sees hits up to tmax(ray), where it crosses the plane clip_end ahead
//   (for a ray at angle a to the axis, distances clip / cos a along it);
// - thin lens (perspective, aperture_radius > 0): the ray leaves a point of
//   the lens disk (radius aperture_radius in the right/up plane, sampled by
//   `lens`, two uniform numbers) toward the point the pinhole ray meets on
//   the plane focus_distance ahead along `direction`, so that plane is sharp.
// With the defaults (no shift, no clipping, aperture 0) every ray is POV-Ray's.
#pragma once

#include <cmath>

#include "core/base/error.h"
#include "core/lights/area_light.h"
#include "core/math/ray.h"
#include "core/desc/scene_desc.h"

namespace lucent {

class Camera {
 public:
  Camera(const CameraDesc& d, int width, int height)
      : d_(d), inv_w_(1.0 / width), inv_h_(1.0 / height), forward_(glm::normalize(d.direction)) {
    if (!std::isfinite(d.shift.x) || !std::isfinite(d.shift.y) || !std::isfinite(d.aperture_radius) ||
        !std::isfinite(d.focus_distance) || !std::isfinite(d.clip_start) || std::isnan(d.clip_end))
      throw Error(d.loc, "camera: shift, clipping, aperture and focus distance must be finite");
    if (d.clip_start < 0.0 || !(d.clip_end > d.clip_start))
      throw Error(d.loc, "camera: clipping needs 0 <= clip_start < clip_end");
    if (d.aperture_radius < 0.0) throw Error(d.loc, "camera: the aperture radius must not be negative");
    thin_lens_ = d.kind == CameraDesc::Kind::Perspective && d.aperture_radius > 0.0;
    if (thin_lens_ && !(d.focus_distance > 0.0))
      throw Error(d.loc, "camera: depth of field needs a positive focus distance");
    if (thin_lens_) {
      lens_u_ = glm::normalize(d.right);
      lens_v_ = glm::normalize(d.up);
    }
    tmax_ = d.clip_end - d.clip_start;
  }

  // Whether rays need the two lens numbers (the path tracer draws them only then).
  bool thin_lens() const { return thin_lens_; }
  // How far beyond its origin camera ray `r` may see: to the clip_end plane.
  double tmax(const Ray& r) const {
    if (tmax_ == kInfinity) return kInfinity;
    return tmax_ / axial(r);
  }
  // The unit forward axis (the depth pass measures along it).
  const Vec3& forward() const { return forward_; }
  const Vec3& location() const { return d_.location; }

  Ray ray(double fx, double fy, const Vec2& lens = Vec2(0.5, 0.5)) const {
    double x0 = fx * inv_w_ - 0.5 + d_.shift.x;
    double y0 = 0.5 - fy * inv_h_ + d_.shift.y;
    Ray r;
    if (d_.kind == CameraDesc::Kind::Orthographic) {
      r = {d_.location + x0 * d_.right + y0 * d_.up, forward_};
    } else {
      Vec3 dir = d_.direction + x0 * d_.right + y0 * d_.up;
      if (thin_lens_) {
        Vec3 focus = d_.location + dir * (d_.focus_distance / glm::dot(dir, forward_));
        Vec2 l = concentric_disk(lens) * d_.aperture_radius;
        Vec3 origin = d_.location + lens_u_ * l.x + lens_v_ * l.y;
        r = {origin, glm::normalize(focus - origin)};
      } else {
        r = {d_.location, glm::normalize(dir)};
      }
    }
    if (d_.clip_start > 0.0) r.origin += r.direction * (d_.clip_start / axial(r));
    return r;
  }

 private:
  // The cosine of the ray's angle to the forward axis (1 for orthographic).
  double axial(const Ray& r) const {
    return d_.kind == CameraDesc::Kind::Orthographic ? 1.0 : std::max(glm::dot(r.direction, forward_), 1e-6);
  }

  CameraDesc d_;
  double inv_w_, inv_h_;
  Vec3 forward_;
  bool thin_lens_ = false;
  Vec3 lens_u_{1.0, 0.0, 0.0}, lens_v_{0.0, 1.0, 0.0};
  double tmax_ = kInfinity;
};

}  // namespace lucent
