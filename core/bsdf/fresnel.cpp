// Fresnel reflectance and the reflection / refraction directions.
#include "core/bsdf/fresnel.h"

#include <algorithm>
#include <cmath>

namespace lucent {

double schlick_weight(double cos_theta) {
  double m = std::clamp(1.0 - cos_theta, 0.0, 1.0);
  double m2 = m * m;
  return m2 * m2 * m;
}

double fresnel_schlick(double f0, double cos_theta) {
  return f0 + (1.0 - f0) * schlick_weight(cos_theta);
}

Color fresnel_schlick(const Color& f0, double cos_theta) {
  return f0 + (Color(1.0) - f0) * schlick_weight(cos_theta);
}

double f0_from_ior(double ior) {
  double r = (ior - 1.0) / (ior + 1.0);
  return r * r;
}

double fresnel_dielectric(double cos_i, double eta) {
  cos_i = std::clamp(cos_i, -1.0, 1.0);
  if (cos_i < 0.0) {
    eta = 1.0 / eta;
    cos_i = -cos_i;
  }
  double sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1.0) return 1.0;
  double cos_t = std::sqrt(std::max(0.0, 1.0 - sin2_t));
  double r_parl = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  double r_perp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5 * (r_parl * r_parl + r_perp * r_perp);
}

bool refract(const Vec3& w, const Vec3& n, double eta, Vec3& wt) {
  double cos_i = glm::dot(w, n);
  double sin2_t = std::max(0.0, 1.0 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1.0) return false;
  double cos_t = std::sqrt(1.0 - sin2_t);
  wt = -w / eta + (cos_i / eta - cos_t) * n;
  return true;
}

}  // namespace lucent
