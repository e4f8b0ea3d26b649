// The GGX / Trowbridge-Reitz microfacet distribution (isotropic): the normal
// distribution D, Smith's Lambda, G1 and the height-correlated G2, and
// sampling of the distribution of visible normals (Dupuy & Benyoub 2023,
// "Sampling Visible GGX Normals with Spherical Caps") with its pdf.
// Directions are in the local frame (z = the macro normal); microfacet
// normals always have wm.z > 0. Also the GGX reflection lobe shared by the
// metal and the dielectric specular (D G2 / (4 |cos_o| |cos_i|), no Fresnel).
#pragma once

#include "core/math/types.h"

namespace lucent {

class Ggx {
 public:
  // Alphas below this give a delta (perfectly smooth) lobe; the microfacet
  // alpha is clamped to it from below so that D stays finite.
  static constexpr double kSmoothAlpha = 1e-3;

  explicit Ggx(double alpha);
  double alpha() const { return alpha_; }
  // True when the requested alpha was below kSmoothAlpha.
  bool smooth() const { return smooth_; }

  // D(wm), normalised so that the integral of D(wm) cos(theta_m) is 1.
  double d(const Vec3& wm) const;
  double lambda(const Vec3& w) const;
  double g1(const Vec3& w) const { return 1.0 / (1.0 + lambda(w)); }
  // Height-correlated Smith masking-shadowing: 1 / (1 + Lambda_o + Lambda_i).
  double g2(const Vec3& wo, const Vec3& wi) const { return 1.0 / (1.0 + lambda(wo) + lambda(wi)); }
  // The visible-normal density seen from w: G1(w) max(0, w.wm) D(wm) / |w.z|
  // (integrates to 1 over the hemisphere of wm).
  double visible_d(const Vec3& w, const Vec3& wm) const;
  // A visible normal for a direction w with w.z > 0, from u in [0,1)^2.
  Vec3 sample_visible(const Vec3& w, const Vec2& u) const;

 private:
  double alpha_;
  bool smooth_;
};

// The GGX specular reflection lobe without Fresnel, for wo.z > 0: f, pdf
// (visible-normal sampling) and sampling. wi below the surface gives 0.
double ggx_reflection_f(const Ggx& ggx, const Vec3& wo, const Vec3& wi);
double ggx_reflection_pdf(const Ggx& ggx, const Vec3& wo, const Vec3& wi);
// False when the reflected direction falls below the surface.
bool ggx_reflection_sample(const Ggx& ggx, const Vec3& wo, const Vec2& u, Vec3& wi);

}  // namespace lucent
