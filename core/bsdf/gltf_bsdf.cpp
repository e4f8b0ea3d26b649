// The glTF 2.0 metallic-roughness BSDF (specification Appendix B, with
// KHR_materials_transmission and KHR_materials_ior), as a mixture of the
// lobes in lobes.h:
//   f = metallic * F_schlick(base_color, wo.wm) * spec
//     + (1 - metallic)(1 - transmission) *
//         [F_schlick(f0, wo.wm) * spec + (1 - F_schlick(f0, |wo.z|)) * base_color / pi]
//     + (1 - metallic) transmission * dielectric(ior, tint = base_color)
// where spec = D G2 / (4 |wo.z| |wi.z|) (GGX, height-correlated Smith) and
// f0 = ((ior - 1)/(ior + 1))^2. The spec writes fresnel_mix with the Fresnel
// at wo.wm for the diffuse base too; with the half vector of a diffuse pair
// that lets the sum reflect up to ~1.9 at grazing angles, so the diffuse is
// weighted by 1 - F at wo.n instead (directional albedo <= 1; not
// reciprocal, which a unidirectional path tracer does not need). See
// docs/DESIGN.md "BSDFs" for how this differs from Blender 3.4's Principled.
#include <algorithm>
#include <cmath>

#include "core/bsdf/bsdf.h"
#include "core/bsdf/fresnel.h"
#include "core/bsdf/lobes.h"
#include "core/bsdf/microfacet.h"

namespace lucent {

namespace {

double average(const Color& c) {
  return (c.x + c.y + c.z) / 3.0;
}
double clamp01(double v) {
  return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
}

}  // namespace

GltfBsdf::GltfBsdf(const GltfBsdfParams& p) : p_(p) {
  for (int k = 0; k < 3; ++k)
    p_.base_color[k] = std::isfinite(p_.base_color[k]) ? std::max(p_.base_color[k], 0.0) : 0.0;
  p_.metallic = clamp01(p_.metallic);
  p_.roughness = clamp01(p_.roughness);
  p_.transmission = clamp01(p_.transmission);
  if (!(p_.ior >= 1.0) || !std::isfinite(p_.ior)) p_.ior = p_.ior < 1.0 ? 1.0 : 1.5;
  alpha_ = p_.roughness * p_.roughness;
  f0_ = f0_from_ior(p_.ior);
  p_.specular = clamp01(p_.specular);
  w_metal_ = p_.metallic;
  w_opaque_ = (1.0 - p_.metallic) * (1.0 - p_.transmission);
  w_trans_ = (1.0 - p_.metallic) * p_.transmission;
}

Color GltfBsdf::reflection_fresnel(double c) const {
  return w_metal_ * fresnel_schlick(p_.base_color, c) + Color(w_opaque_ * p_.specular * fresnel_schlick(f0_, c));
}

GltfBsdf::LobeProbs GltfBsdf::probs(const Vec3& wo) const {
  double c = std::abs(wo.z);
  double fd = std::clamp(p_.specular * fresnel_schlick(f0_, c), 0.02, 0.98);
  double base = average(p_.base_color);
  LobeProbs e;
  e.refl = w_metal_ * average(fresnel_schlick(p_.base_color, c)) + w_opaque_ * fd;
  e.diff = w_opaque_ * (1.0 - fd) * base;
  e.diel = w_trans_ * (fd + (1.0 - fd) * base);
  // Floors: a lobe that contributes anywhere is sampled sometimes.
  if (w_metal_ + w_opaque_ > 0.0) e.refl = std::max(e.refl, 0.02 * (w_metal_ + w_opaque_));
  if (w_opaque_ > 0.0 && base > 0.0) e.diff = std::max(e.diff, 0.02 * w_opaque_);
  if (w_trans_ > 0.0) e.diel = std::max(e.diel, 0.02 * w_trans_);
  double sum = e.refl + e.diff + e.diel;
  if (!(sum > 0.0)) return {1.0, 0.0, 0.0};
  return {e.refl / sum, e.diff / sum, e.diel / sum};
}

Color GltfBsdf::eval(const Vec3& wo, const Vec3& wi) const {
  if (wo.z == 0.0 || wi.z == 0.0) return Color(0.0);
  Color f(0.0);
  if (wo.z * wi.z > 0.0) {
    double s = wo.z < 0.0 ? -1.0 : 1.0;
    Vec3 o = flip_z(wo, s), i = flip_z(wi, s);
    Ggx ggx(alpha_);
    if (!ggx.smooth()) {
      Vec3 wm = glm::normalize(o + i);
      f += reflection_fresnel(glm::dot(o, wm)) * ggx_reflection_f(ggx, o, i);
    }
    if (w_opaque_ > 0.0)
      f += (w_opaque_ * (1.0 - p_.specular * fresnel_schlick(f0_, o.z)) / kPi) * p_.base_color;
  }
  if (w_trans_ > 0.0)
    f += w_trans_ * DielectricLobe(alpha_, p_.ior, p_.thin, p_.base_color).eval(wo, wi);
  return f;
}

double GltfBsdf::pdf(const Vec3& wo, const Vec3& wi) const {
  if (wo.z == 0.0 || wi.z == 0.0) return 0.0;
  LobeProbs pr = probs(wo);
  double pdf = 0.0;
  if (wo.z * wi.z > 0.0) {
    double s = wo.z < 0.0 ? -1.0 : 1.0;
    Ggx ggx(alpha_);
    if (!ggx.smooth() && pr.refl > 0.0)
      pdf += pr.refl * ggx_reflection_pdf(ggx, flip_z(wo, s), flip_z(wi, s));
    if (pr.diff > 0.0) pdf += pr.diff * LambertLobe().pdf(wo, wi);
  }
  if (pr.diel > 0.0)
    pdf += pr.diel * DielectricLobe(alpha_, p_.ior, p_.thin, p_.base_color).pdf(wo, wi);
  return pdf;
}

bool GltfBsdf::sample(const Vec3& wo, double u_lobe, const Vec2& u, BsdfSample& out) const {
  if (wo.z == 0.0) return false;
  LobeProbs pr = probs(wo);
  double s = wo.z < 0.0 ? -1.0 : 1.0;
  Vec3 o = flip_z(wo, s);
  Lobe lobe;
  Vec3 wi;
  if (u_lobe < pr.refl) {
    Ggx ggx(alpha_);
    if (ggx.smooth()) {
      out.wi = flip_z(Vec3(-o.x, -o.y, o.z), s);
      out.f = Color(0.0);
      out.pdf = 0.0;
      out.weight = reflection_fresnel(o.z) / pr.refl;
      out.lobe = Lobe::Specular;
      out.delta = true;
      return true;
    }
    Vec3 i;
    if (!ggx_reflection_sample(ggx, o, u, i)) return false;
    wi = flip_z(i, s);
    lobe = Lobe::Glossy;
  } else if (u_lobe < pr.refl + pr.diff) {
    BsdfSample ls;
    if (!LambertLobe().sample(wo, u, ls)) return false;
    wi = ls.wi;
    lobe = Lobe::Diffuse;
  } else {
    if (!(pr.diel > 0.0)) return false;
    double uc = std::min((u_lobe - pr.refl - pr.diff) / pr.diel, 1.0 - 1e-16);
    BsdfSample ds;
    if (!DielectricLobe(alpha_, p_.ior, p_.thin, p_.base_color).sample(wo, uc, u, ds)) return false;
    if (ds.delta) {
      out = ds;
      out.weight = ds.weight * (w_trans_ / pr.diel);
      return true;
    }
    wi = ds.wi;
    lobe = ds.lobe;
  }
  // A non-delta direction: the mixture's full f and pdf (MIS-ready).
  double pdf = this->pdf(wo, wi);
  if (!(pdf > 0.0)) return false;
  out.wi = wi;
  out.f = eval(wo, wi);
  out.pdf = pdf;
  out.weight = out.f * std::abs(wi.z) / pdf;
  out.lobe = lobe;
  out.delta = false;
  return true;
}

Color GltfBsdf::albedo() const {
  double f0 = p_.specular * f0_;
  Color opaque = Color(f0) + (1.0 - f0) * p_.base_color;
  Color dielectric = Color(f0_) + (1.0 - f0_) * p_.base_color;
  return w_metal_ * p_.base_color + w_opaque_ * opaque + w_trans_ * dielectric;
}

bool GltfBsdf::is_delta() const {
  bool diffuse = w_opaque_ > 0.0 && max_component(p_.base_color) > 0.0;
  return Ggx(alpha_).smooth() && !diffuse;
}

}  // namespace lucent
