// The elementary BSDF lobes the glTF model is built from, each with eval,
// pdf and sample on local directions (see bsdf.h for the conventions):
// Lambertian diffuse, a GGX conductor with Schlick's Fresnel, and a GGX
// dielectric interface (Walter et al. 2007) that reflects and transmits,
// either refracting through a volume or thin-walled (no bending). All are
// two-sided: a wo below the surface is handled by mirroring in z.
#pragma once

#include "core/bsdf/bsdf.h"
#include "core/bsdf/microfacet.h"

namespace lucent {

// Mirror a direction in the surface plane when s < 0.
inline Vec3 flip_z(const Vec3& v, double s) {
  return {v.x, v.y, s < 0.0 ? -v.z : v.z};
}

// f = 1/pi on wo's side; cosine-weighted sampling.
class LambertLobe {
 public:
  double eval(const Vec3& wo, const Vec3& wi) const;
  double pdf(const Vec3& wo, const Vec3& wi) const;
  bool sample(const Vec3& wo, const Vec2& u, BsdfSample& out) const;
};

// GGX reflection with Schlick's Fresnel F(wo.wm) = f0 + (1 - f0)(1 - wo.wm)^5.
class ConductorLobe {
 public:
  ConductorLobe(double alpha, const Color& f0) : ggx_(alpha), f0_(f0) {}
  Color eval(const Vec3& wo, const Vec3& wi) const;
  double pdf(const Vec3& wo, const Vec3& wi) const;
  bool sample(const Vec3& wo, const Vec2& u, BsdfSample& out) const;
  bool smooth() const { return ggx_.smooth(); }

 private:
  Ggx ggx_;
  Color f0_;
};

// A dielectric interface of relative ior `ior` (inside over outside; wo.z < 0
// means wo is inside). Reflection is untinted; transmission is multiplied by
// `tint`. Volumetric (thin = false): exact Fresnel, refraction by Snell's law
// and the Walter et al. BTDF, divided by eta^2 because the path tracer
// carries radiance (pbrt-v4's TransportMode::Radiance): radiance entering a
// denser medium is compressed into a smaller solid angle. Thin-walled: the
// glTF KHR_materials_transmission BTDF, i.e. the specular BRDF evaluated
// with wi mirrored through the surface plane, Schlick's Fresnel with
// F0 = f0_from_ior(ior), and no eta^2 factor (same medium both sides).
// Sampling picks reflection or transmission with probability F(wo.wm).
class DielectricLobe {
 public:
  DielectricLobe(double alpha, double ior, bool thin, const Color& tint);
  Color eval(const Vec3& wo, const Vec3& wi) const;
  double pdf(const Vec3& wo, const Vec3& wi) const;
  // uc picks reflection or transmission, u the microfacet normal.
  bool sample(const Vec3& wo, double uc, const Vec2& u, BsdfSample& out) const;
  bool smooth() const { return smooth_; }
  // The Fresnel reflectance for a microfacet at cosine cos_o with wo, seen
  // from outside (outside = true) or inside.
  double fresnel(double cos_o, bool outside) const;

 private:
  // eta_t / eta_i for a wo on the given side.
  double eta_from(bool outside) const { return outside ? ior_ : 1.0 / ior_; }
  Ggx ggx_;
  double ior_;
  bool thin_;
  bool smooth_;
  Color tint_;
  double f0_;
};

}  // namespace lucent
