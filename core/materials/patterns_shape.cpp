// Geometric continuous patterns: gradient, radial, onion, leopard, boxed,
// spherical and cylindrical.
//
// POV-Ray facts (pattern.cpp):
//  * gradient: p . v with v normalised (by the parser); a value above 1 is
//    reduced with fmod(v, 1), a negative one is left for the evaluator's wrap.
//  * radial: 0.25 + (atan2(x, z) + pi) / (2 pi), or 0.25 within 0.001 of the
//    y axis; above 1 it is wrapped later by the frequency fmod.
//  * onion: fmod(|p|, 1). leopard: ((sin x + sin y + sin z) / 3)^2.
//  * boxed (max |coordinate|), spherical (|p|) and cylindrical (distance from
//    the y axis) go through POV-Ray's CLIP_DENSITY: 1 - r for r in [0, 1],
//    0 beyond 1 (and 1 for r < 0).
#include <cmath>

#include "core/materials/pattern.h"

namespace lucent {

namespace {

double clip_density(double r) {
  if (r < 0.0) return 1.0;
  if (r > 1.0) return 0.0;
  return 1.0 - r;
}

class GradientPattern final : public Pattern {
 public:
  explicit GradientPattern(const Vec3& axis) {
    double len = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    axis_ = len > 0.0 ? axis * (1.0 / len) : Vec3(0.0);  // as POV-Ray: times 1/len
  }
  double value(const Vec3& p) const override {
    double r = p.x * axis_.x + p.y * axis_.y + p.z * axis_.z;
    return r > 1.0 ? std::fmod(r, 1.0) : r;
  }

 private:
  Vec3 axis_;
};

class RadialPattern final : public Pattern {
 public:
  double value(const Vec3& p) const override {
    if (std::fabs(p.x) < 0.001 && std::fabs(p.z) < 0.001) return 0.25;
    return 0.25 + (std::atan2(p.x, p.z) + kPi) / (2.0 * kPi);
  }
};

class OnionPattern final : public Pattern {
 public:
  double value(const Vec3& p) const override {
    return std::fmod(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), 1.0);
  }
};

class LeopardPattern final : public Pattern {
 public:
  double value(const Vec3& p) const override {
    double s = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0;
    return s * s;
  }
};

class BoxedPattern final : public Pattern {
 public:
  double value(const Vec3& p) const override {
    return clip_density(std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z))));
  }
};

class SphericalPattern final : public Pattern {
 public:
  double value(const Vec3& p) const override {
    return clip_density(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z));
  }
};

class CylindricalPattern final : public Pattern {
 public:
  double value(const Vec3& p) const override {
    return clip_density(std::sqrt(p.x * p.x + p.z * p.z));
  }
};

}  // namespace

std::unique_ptr<Pattern> make_gradient_pattern(const PatternParams& params) {
  return std::make_unique<GradientPattern>(params.gradient);
}

std::unique_ptr<Pattern> make_radial_pattern(const PatternParams& /*params*/) {
  return std::make_unique<RadialPattern>();
}

std::unique_ptr<Pattern> make_onion_pattern(const PatternParams& /*params*/) {
  return std::make_unique<OnionPattern>();
}

std::unique_ptr<Pattern> make_leopard_pattern(const PatternParams& /*params*/) {
  return std::make_unique<LeopardPattern>();
}

std::unique_ptr<Pattern> make_boxed_pattern(const PatternParams& /*params*/) {
  return std::make_unique<BoxedPattern>();
}

std::unique_ptr<Pattern> make_spherical_pattern(const PatternParams& /*params*/) {
  return std::make_unique<SphericalPattern>();
}

std::unique_ptr<Pattern> make_cylindrical_pattern(const PatternParams& /*params*/) {
  return std::make_unique<CylindricalPattern>();
}


}  // namespace lucent
