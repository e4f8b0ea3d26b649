// Helpers the pixel samplers share (pixel_sampler.cpp, contrast_sampler.cpp):
// film pixels from samples, POV-Ray's antialias gamma curve and colour
// distance, and counter-based stratified jitter. Internal to core/sampling.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/sampling/pixel_sampler.h"

namespace lucent::sampler_detail {

inline glm::vec4 to_float(const SampleColor& c) {
  return glm::vec4(c);
}

inline glm::vec4 film_pixel(const glm::vec4& c) {
  return glm::vec4(c.x, c.y, c.z, 1.0f - std::clamp(c.w, 0.0f, 1.0f));
}

// POV-Ray's antialias gamma curve: x -> max(x, 0)^(1/gamma), or nothing.
class AaGammaCurve {
 public:
  explicit AaGammaCurve(double gamma) {
    if (gamma > 0.0) {
      exponent_ = 1.0f / static_cast<float>(gamma);
      neutral_ = std::fabs(1.0 - double(exponent_)) <= 0.01;
    }
  }
  glm::vec4 encode(const glm::vec4& c) const {
    if (neutral_) return c;
    return glm::vec4(channel(c.x), channel(c.y), channel(c.z), c.w);
  }

 private:
  float channel(float v) const {
    return static_cast<float>(std::pow(double(std::max(v, 0.0f)), double(exponent_)));
  }
  float exponent_ = 1.0f;
  bool neutral_ = true;
};

inline double colour_distance(const glm::vec4& a, const glm::vec4& b) {
  return double(std::fabs(a.x - b.x)) + double(std::fabs(a.y - b.y)) +
         double(std::fabs(a.z - b.z)) + double(std::fabs(a.w - b.w));
}

// Counter-based hashing for stratified jitter: every sample's offsets are a
// pure function of (seed, pixel, sample index), so no RNG state is shared.
inline uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// The top 53 bits of a hash as a double in [0, 1).
inline double unit_from_bits(uint64_t h) {
  return double(h >> 11) * 0x1.0p-53;
}

inline Vec2 stratified_offset(uint64_t seed, int x, int y, int sample) {
  const uint64_t pixel = uint64_t(uint32_t(x)) | (uint64_t(uint32_t(y)) << 32);
  const uint64_t h = mix64(mix64(mix64(seed) ^ pixel) ^ uint64_t(uint32_t(sample)));
  return Vec2(unit_from_bits(h), unit_from_bits(mix64(h ^ 0x5851f42d4c957f2dull)));
}

}  // namespace lucent::sampler_detail
