// Lambert, GGX conductor and GGX dielectric lobes.
#include "core/bsdf/lobes.h"

#include <algorithm>
#include <cmath>

#include "core/bsdf/fresnel.h"

namespace lucent {

namespace {

double side(const Vec3& wo) {
  return wo.z < 0.0 ? -1.0 : 1.0;
}

}  // namespace

// ---- Lambert ----

double LambertLobe::eval(const Vec3& wo, const Vec3& wi) const {
  return wo.z * wi.z > 0.0 ? 1.0 / kPi : 0.0;
}

double LambertLobe::pdf(const Vec3& wo, const Vec3& wi) const {
  return wo.z * wi.z > 0.0 ? std::abs(wi.z) / kPi : 0.0;
}

bool LambertLobe::sample(const Vec3& wo, const Vec2& u, BsdfSample& out) const {
  if (wo.z == 0.0) return false;
  double r = std::sqrt(u.x);
  double phi = 2.0 * kPi * u.y;
  double z = std::sqrt(std::max(0.0, 1.0 - u.x));
  if (!(z > 0.0)) return false;
  out.wi = flip_z(Vec3(r * std::cos(phi), r * std::sin(phi), z), side(wo));
  out.f = Color(1.0 / kPi);
  out.pdf = z / kPi;
  out.weight = Color(1.0);
  out.lobe = Lobe::Diffuse;
  out.delta = false;
  return true;
}

// ---- GGX conductor ----

Color ConductorLobe::eval(const Vec3& wo, const Vec3& wi) const {
  if (ggx_.smooth() || wo.z * wi.z <= 0.0) return Color(0.0);
  double s = side(wo);
  Vec3 o = flip_z(wo, s), i = flip_z(wi, s);
  Vec3 wm = glm::normalize(o + i);
  return fresnel_schlick(f0_, glm::dot(o, wm)) * ggx_reflection_f(ggx_, o, i);
}

double ConductorLobe::pdf(const Vec3& wo, const Vec3& wi) const {
  if (ggx_.smooth() || wo.z * wi.z <= 0.0) return 0.0;
  double s = side(wo);
  return ggx_reflection_pdf(ggx_, flip_z(wo, s), flip_z(wi, s));
}

bool ConductorLobe::sample(const Vec3& wo, const Vec2& u, BsdfSample& out) const {
  if (wo.z == 0.0) return false;
  double s = side(wo);
  Vec3 o = flip_z(wo, s);
  if (ggx_.smooth()) {
    out.wi = flip_z(Vec3(-o.x, -o.y, o.z), s);
    out.f = Color(0.0);
    out.pdf = 0.0;
    out.weight = fresnel_schlick(f0_, o.z);
    out.lobe = Lobe::Specular;
    out.delta = true;
    return true;
  }
  Vec3 i;
  if (!ggx_reflection_sample(ggx_, o, u, i)) return false;
  double pdf = ggx_reflection_pdf(ggx_, o, i);
  if (!(pdf > 0.0)) return false;
  Vec3 wm = glm::normalize(o + i);
  out.wi = flip_z(i, s);
  out.f = fresnel_schlick(f0_, glm::dot(o, wm)) * ggx_reflection_f(ggx_, o, i);
  out.pdf = pdf;
  out.weight = out.f * i.z / pdf;
  out.lobe = Lobe::Glossy;
  out.delta = false;
  return true;
}

// ---- GGX dielectric ----

DielectricLobe::DielectricLobe(double alpha, double ior, bool thin, const Color& tint)
    : ggx_(alpha), ior_(ior), thin_(thin), smooth_(ggx_.smooth()), tint_(tint) {
  if (!(ior_ > 0.0)) ior_ = 1.0;
  // An index-matched volume neither reflects nor bends: it passes light
  // straight through, which is the smooth thin-walled case.
  if (!thin_ && std::abs(ior_ - 1.0) < 1e-4) {
    thin_ = true;
    smooth_ = true;
  }
  f0_ = f0_from_ior(ior_);
}

double DielectricLobe::fresnel(double cos_o, bool outside) const {
  return thin_ ? fresnel_schlick(f0_, cos_o) : fresnel_dielectric(cos_o, eta_from(outside));
}

namespace {

// The microfacet normal of a refraction pair (o above, i below) with
// etap = eta_t / eta_i; false for pairs no microfacet refracts into.
bool refraction_normal(const Vec3& o, const Vec3& i, double etap, Vec3& wm) {
  Vec3 h = o + i * etap;
  double len = glm::length(h);
  if (!(len > 0.0)) return false;
  wm = h / len;
  if (wm.z < 0.0) wm = -wm;
  return glm::dot(o, wm) > 0.0 && glm::dot(i, wm) < 0.0;
}

}  // namespace

Color DielectricLobe::eval(const Vec3& wo, const Vec3& wi) const {
  if (smooth_ || wo.z == 0.0 || wi.z == 0.0) return Color(0.0);
  bool outside = wo.z > 0.0;
  double s = side(wo);
  Vec3 o = flip_z(wo, s), i = flip_z(wi, s);
  if (i.z > 0.0) {
    Vec3 wm = glm::normalize(o + i);
    return Color(fresnel(glm::dot(o, wm), outside) * ggx_reflection_f(ggx_, o, i));
  }
  if (thin_) {
    Vec3 r(i.x, i.y, -i.z);
    Vec3 wm = glm::normalize(o + r);
    return tint_ * ((1.0 - fresnel(glm::dot(o, wm), outside)) * ggx_reflection_f(ggx_, o, r));
  }
  double etap = eta_from(outside);
  Vec3 wm;
  if (!refraction_normal(o, i, etap, wm)) return Color(0.0);
  double co = glm::dot(o, wm), ci = glm::dot(i, wm);
  double denom = (ci + co / etap) * (ci + co / etap);
  double t = 1.0 - fresnel(co, outside);
  double ft = t * ggx_.d(wm) * ggx_.g2(o, i) * std::abs(ci * co) / (std::abs(i.z) * o.z * denom);
  return tint_ * (ft / (etap * etap));
}

double DielectricLobe::pdf(const Vec3& wo, const Vec3& wi) const {
  if (smooth_ || wo.z == 0.0 || wi.z == 0.0) return 0.0;
  bool outside = wo.z > 0.0;
  double s = side(wo);
  Vec3 o = flip_z(wo, s), i = flip_z(wi, s);
  if (i.z > 0.0) {
    Vec3 wm = glm::normalize(o + i);
    return fresnel(glm::dot(o, wm), outside) * ggx_reflection_pdf(ggx_, o, i);
  }
  if (thin_) {
    Vec3 r(i.x, i.y, -i.z);
    Vec3 wm = glm::normalize(o + r);
    return (1.0 - fresnel(glm::dot(o, wm), outside)) * ggx_reflection_pdf(ggx_, o, r);
  }
  double etap = eta_from(outside);
  Vec3 wm;
  if (!refraction_normal(o, i, etap, wm)) return 0.0;
  double co = glm::dot(o, wm), ci = glm::dot(i, wm);
  double denom = (ci + co / etap) * (ci + co / etap);
  // dwm/dwi of refraction (Walter et al. eq. 17).
  double dwm_dwi = std::abs(ci) / denom;
  return (1.0 - fresnel(co, outside)) * ggx_.visible_d(o, wm) * dwm_dwi;
}

bool DielectricLobe::sample(const Vec3& wo, double uc, const Vec2& u, BsdfSample& out) const {
  if (wo.z == 0.0) return false;
  bool outside = wo.z > 0.0;
  double s = side(wo);
  Vec3 o = flip_z(wo, s);
  double etap = eta_from(outside);
  if (smooth_) {
    double fr = fresnel(o.z, outside);
    out.f = Color(0.0);
    out.pdf = 0.0;
    out.delta = true;
    if (uc < fr) {
      out.wi = flip_z(Vec3(-o.x, -o.y, o.z), s);
      out.weight = Color(1.0);
      out.lobe = Lobe::Specular;
      return true;
    }
    out.lobe = Lobe::Transmission;
    if (thin_) {
      out.wi = -wo;
      out.weight = tint_;
      return true;
    }
    Vec3 t;
    if (!refract(o, Vec3(0, 0, 1), etap, t)) return false;
    out.wi = flip_z(t, s);
    out.weight = tint_ / (etap * etap);
    return true;
  }
  Vec3 wm = ggx_.sample_visible(o, u);
  double co = glm::dot(o, wm);
  if (!(co > 0.0)) return false;
  double fr = fresnel(co, outside);
  double vis = ggx_.visible_d(o, wm);
  Vec3 i;
  if (uc < fr) {
    i = reflect(o, wm);
    if (i.z <= 0.0) return false;
    out.f = Color(fr * ggx_reflection_f(ggx_, o, i));
    out.pdf = fr * vis / (4.0 * co);
    out.lobe = Lobe::Glossy;
  } else if (thin_) {
    Vec3 r = reflect(o, wm);
    if (r.z <= 0.0) return false;
    i = Vec3(r.x, r.y, -r.z);
    out.f = tint_ * ((1.0 - fr) * ggx_reflection_f(ggx_, o, r));
    out.pdf = (1.0 - fr) * vis / (4.0 * co);
    out.lobe = Lobe::Transmission;
  } else {
    if (!refract(o, wm, etap, i) || i.z >= 0.0) return false;
    double ci = glm::dot(i, wm);
    double denom = (ci + co / etap) * (ci + co / etap);
    double ft =
        (1.0 - fr) * ggx_.d(wm) * ggx_.g2(o, i) * std::abs(ci * co) / (std::abs(i.z) * o.z * denom);
    out.f = tint_ * (ft / (etap * etap));
    out.pdf = (1.0 - fr) * vis * std::abs(ci) / denom;
    out.lobe = Lobe::Transmission;
  }
  if (!(out.pdf > 0.0)) return false;
  out.wi = flip_z(i, s);
  out.weight = out.f * std::abs(i.z) / out.pdf;
  out.delta = false;
  return true;
}

}  // namespace lucent
