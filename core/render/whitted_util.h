// Small POV-Ray formulas the Whitted integrator's files share: greyscale,
// the filter colour of a pigment, the metallic Fresnel term and fade
// absorption.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/math/types.h"
#include "core/desc/material_desc.h"

namespace lucent::whitted_detail {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

inline double greyscale(const Color& c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }
inline bool near_black(const Color& c) {
  return std::fabs(c.r) < kEpsilon && std::fabs(c.g) < kEpsilon && std::fabs(c.b) < kEpsilon;
}
inline Color filter_color(const ColorFT& c) { return c.rgb * c.filter + Color(c.transmit); }

// POV-Ray's empirical metallic Fresnel term for an angle with cosine `cos_angle`.
inline double metallic_fresnel(double cos_angle) {
  double x = std::fabs(std::acos(std::clamp(cos_angle, -1.0, 1.0))) / (kPi / 2.0);
  double f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
  return std::clamp(f, 0.0, 1.0);
}

// Distance absorption of an interior over `depth` (fade_distance/fade_power).
inline Color fade(const InteriorDesc& in, double depth) {
  if (!(std::fabs(in.fade_distance) > kEpsilon)) return Color(1.0);
  if (in.fade_power >= 1000.0) return glm::exp(-(Color(1.0) - in.fade_color) * (depth / in.fade_distance));
  double k = 1.0 + std::pow(depth / in.fade_distance, in.fade_power);
  return in.fade_color + (Color(1.0) - in.fade_color) / k;
}

// A 64-bit mix (splitmix64's finaliser): seeds for the radiosity patterns.
inline uint64_t mix_bits(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
inline uint64_t mix_seed(uint64_t seed, uint64_t value) {
  return mix_bits(seed ^ (value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2)));
}
// A uniform number in [0, 1) from the top 53 bits.
inline double unit_double(uint64_t bits) { return double(bits >> 11) * 0x1.0p-53; }

}  // namespace lucent::whitted_detail
