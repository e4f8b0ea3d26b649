// The vector types Lucent uses everywhere: GLM, in double precision for
// geometry and shading. Float appears only at the Embree boundary and the film.
#pragma once

#include <glm/glm.hpp>
#include <cmath>
#include <limits>

namespace lucent {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat4 = glm::dmat4;
using Color = glm::dvec3;  // linear RGB

constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline double max_component(const Vec3& v) { return std::max(v.x, std::max(v.y, v.z)); }
inline double min_component(const Vec3& v) { return std::min(v.x, std::min(v.y, v.z)); }
inline double radians(double degrees) { return degrees * (kPi / 180.0); }
// Rec. 709 luminance of a linear colour (light selection, clamping, importance).
inline double luminance(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }
inline bool is_finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool is_finite(const Vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
inline bool is_finite(const Vec4& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

}  // namespace lucent
