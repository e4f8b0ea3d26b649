// GGX: D, Lambda, visible-normal sampling and the reflection lobe.
#include "core/bsdf/microfacet.h"

#include <algorithm>
#include <cmath>

#include "core/bsdf/fresnel.h"

namespace lucent {

Ggx::Ggx(double alpha) : alpha_(std::max(alpha, kSmoothAlpha)), smooth_(!(alpha >= kSmoothAlpha)) {}

double Ggx::d(const Vec3& wm) const {
  if (wm.z <= 0.0) return 0.0;
  double a2 = alpha_ * alpha_;
  double c2 = wm.z * wm.z;
  double denom = 1.0 + c2 * (a2 - 1.0);
  return a2 / (kPi * denom * denom);
}

double Ggx::lambda(const Vec3& w) const {
  double c2 = w.z * w.z;
  if (c2 <= 0.0) return kInfinity;
  double tan2 = std::max(0.0, 1.0 - c2) / c2;
  return 0.5 * (std::sqrt(1.0 + alpha_ * alpha_ * tan2) - 1.0);
}

double Ggx::visible_d(const Vec3& w, const Vec3& wm) const {
  if (w.z == 0.0) return 0.0;
  double c = glm::dot(w, wm);
  if (c <= 0.0) return 0.0;
  return g1(w) * c * d(wm) / std::abs(w.z);
}

Vec3 Ggx::sample_visible(const Vec3& w, const Vec2& u) const {
  // Stretch to the alpha = 1 configuration, where the visible normals are
  // the normalised sum of w and a uniform point on a spherical cap.
  Vec3 ws = glm::normalize(Vec3(alpha_ * w.x, alpha_ * w.y, w.z));
  double phi = 2.0 * kPi * u.x;
  double z = (1.0 - u.y) * (1.0 + ws.z) - ws.z;
  double sin_theta = std::sqrt(std::clamp(1.0 - z * z, 0.0, 1.0));
  Vec3 h = Vec3(sin_theta * std::cos(phi), sin_theta * std::sin(phi), z) + ws;
  // Unstretch; h.z >= 0 up to rounding.
  Vec3 wm(alpha_ * h.x, alpha_ * h.y, std::max(h.z, 0.0));
  double len = glm::length(wm);
  if (!(len > 0.0)) return Vec3(0, 0, 1);
  wm /= len;
  if (wm.z <= 0.0) wm = glm::normalize(Vec3(wm.x, wm.y, 1e-12));
  return wm;
}

double ggx_reflection_f(const Ggx& ggx, const Vec3& wo, const Vec3& wi) {
  if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
  Vec3 h = wo + wi;
  double len = glm::length(h);
  if (!(len > 0.0)) return 0.0;
  Vec3 wm = h / len;
  return ggx.d(wm) * ggx.g2(wo, wi) / (4.0 * wo.z * wi.z);
}

double ggx_reflection_pdf(const Ggx& ggx, const Vec3& wo, const Vec3& wi) {
  if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
  Vec3 h = wo + wi;
  double len = glm::length(h);
  if (!(len > 0.0)) return 0.0;
  Vec3 wm = h / len;
  double c = glm::dot(wo, wm);
  if (c <= 0.0) return 0.0;
  // dwm/dwi = 1 / (4 wo.wm)
  return ggx.visible_d(wo, wm) / (4.0 * c);
}

bool ggx_reflection_sample(const Ggx& ggx, const Vec3& wo, const Vec2& u, Vec3& wi) {
  if (wo.z <= 0.0) return false;
  Vec3 wm = ggx.sample_visible(wo, u);
  wi = reflect(wo, wm);
  return wi.z > 0.0;
}

}  // namespace lucent
