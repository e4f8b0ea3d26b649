// Spawning secondary rays without self-intersection and without a
// scene-dependent epsilon.
// - Hits on Embree's float triangles use Wächter and Binder's integer-ULP
//   offset along the geometric normal (Ray Tracing Gems, chapter 6): the point
//   moves a fixed number of float ULPs of its own magnitude, which bounds the
//   float intersection error.
// - Hits on analytic shapes are computed in double precision from a double
//   ray; their error is relative to the magnitudes involved (the hit point and
//   the ray origin), so the offset is a fixed tiny fraction of those, in
//   double. That keeps a unit sphere at 1e5 from the origin, or a scene scaled
//   by 1e-4, free of acne without shifting geometry visibly.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/math/types.h"

namespace lucent {

namespace detail {
constexpr float kOffsetOrigin = 1.0f / 32.0f;
constexpr float kOffsetFloatScale = 1.0f / 65536.0f;
constexpr float kOffsetIntScale = 256.0f;

inline float offset_component(float p, float n) {
  if (std::fabs(p) < kOffsetOrigin) return p + kOffsetFloatScale * n;
  // The ULP step in unsigned arithmetic, which wraps where int32_t would
  // overflow (undefined; a NaN or huge p found by fuzz_capi, regression
  // tests/fuzz/regressions/fuzz_capi/ray-offset-int-overflow); for every
  // finite p the bits are the same as before.
  float unit = std::isfinite(n) ? std::clamp(n, -1.0f, 1.0f) : 0.0f;  // n is a unit normal's term
  int32_t of_i = static_cast<int32_t>(kOffsetIntScale * unit);
  uint32_t step = static_cast<uint32_t>((p < 0.0f) ? -of_i : of_i);
  return std::bit_cast<float>(std::bit_cast<uint32_t>(p) + step);
}

inline double max_abs_component(const Vec3& v) {
  return std::max(std::fabs(v.x), std::max(std::fabs(v.y), std::fabs(v.z)));
}
}  // namespace detail

// Float-triangle hit: `p` moved to the side the unit normal `n` points to.
// The result is exactly representable in float.
inline Vec3 offset_ray_origin_float(const Vec3& p, const Vec3& n) {
  float px = static_cast<float>(p.x), py = static_cast<float>(p.y), pz = static_cast<float>(p.z);
  return {detail::offset_component(px, static_cast<float>(n.x)),
          detail::offset_component(py, static_cast<float>(n.y)),
          detail::offset_component(pz, static_cast<float>(n.z))};
}

// Relative size of the double-precision offset (about 2.3e-10).
constexpr double kDoubleOffsetScale = 1.0 / 4294967296.0;

// Analytic hit found from a ray starting at `ray_origin`: `p` moved along the
// unit normal `n` by a tiny fraction of the magnitudes involved.
inline Vec3 offset_ray_origin_double(const Vec3& p, const Vec3& n, const Vec3& ray_origin) {
  double scale = std::max(detail::max_abs_component(p), detail::max_abs_component(ray_origin));
  return p + n * (scale * kDoubleOffsetScale + 1e-300);
}

}  // namespace lucent
