// Environment: light from infinitely far away for the path tracer, a
// constant colour or an equirectangular radiance map (see EnvironmentDesc
// for the mapping, which lines up with a Cycles world texture exported
// through glTF), times a strength. Maps are importance-sampled by
// luminance * sin(theta) with bilinear lookups, so a small bright sun in an
// HDR is found by light sampling instead of by chance.
#pragma once

#include <memory>

#include "core/sampling/distribution.h"
#include "core/desc/scene_desc.h"

namespace lucent {

class Environment {
 public:
  // `image` is desc.image resolved (null for a constant environment); the
  // environment keeps a copy, which shares the image's pixels.
  Environment(const EnvironmentDesc& desc, const ImageDesc* image);

  Color radiance(const Vec3& world_dir) const;
  // A direction toward the environment with its solid-angle pdf and radiance.
  Vec3 sample(const Vec2& u, double& pdf, Color& radiance) const;
  double pdf(const Vec3& world_dir) const;
  // The luminance integrated over all directions (W/m^2 per unit projected
  // area); the light sampler turns it into a power with the scene's size.
  double power() const { return power_; }

  // The mapping of EnvironmentDesc (exposed for tests).
  static Vec2 direction_to_uv(const Vec3& d);
  static Vec3 uv_to_direction(const Vec2& uv);

 private:
  Color lookup(const Vec2& uv) const;

  Color scale_;
  Transform transform_;
  std::unique_ptr<const ImageDesc> image_;  // null: a constant environment
  Distribution2D distribution_;
  double power_ = 0.0;
};

}  // namespace lucent
