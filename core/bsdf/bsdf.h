// The BSDF interface of the path tracer: every scattering model evaluates,
// samples and gives the pdf of directions in a local shading frame whose z
// axis is the shading normal (wo and wi both point away from the surface;
// wo.z < 0 means the path arrives from below, e.g. inside glass).
// eval() returns f(wo, wi) without the cosine; the integrator multiplies by
// |wi.z|. sample() returns the sampled wi, f, the solid-angle pdf, the lobe
// and `weight` = f |wi.z| / pdf; for a delta lobe (perfectly smooth) f and
// pdf are 0 and `weight` is the throughput factor (lobe choice included).
#pragma once

#include <cmath>
#include <cstdint>

#include "core/math/types.h"

namespace lucent {

// Which kind of scattering a sample took (the integrator keeps separate depth
// limits per kind).
enum class Lobe : uint8_t { Diffuse, Glossy, Specular, Transmission };

struct BsdfSample {
  Vec3 wi{0.0};        // local frame, unit
  Color f{0.0};        // f(wo, wi) (zero for delta lobes; use `weight`)
  double pdf = 0.0;    // solid-angle pdf; 0 for delta lobes
  Color weight{0.0};   // f |wi.z| / pdf, or the delta lobe's throughput factor
  Lobe lobe = Lobe::Diffuse;
  bool delta = false;  // perfectly specular: no MIS with light sampling
};

// An orthonormal frame around a unit normal.
struct Frame {
  Vec3 s, t, n;
  Frame() : s(1, 0, 0), t(0, 1, 0), n(0, 0, 1) {}
  Frame(const Vec3& s_, const Vec3& t_, const Vec3& n_) : s(s_), t(t_), n(n_) {}
  // Any frame around n (Duff et al. 2017, branchless).
  static Frame from_normal(const Vec3& n) {
    double sign = std::copysign(1.0, n.z);
    double a = -1.0 / (sign + n.z);
    double b = n.x * n.y * a;
    return {Vec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x), Vec3(b, sign + n.y * n.y * a, -n.y), n};
  }
  // A frame with z = n and x as close as possible to `tangent`.
  static Frame from_normal_tangent(const Vec3& n, const Vec3& tangent);
  Vec3 to_local(const Vec3& v) const { return {glm::dot(v, s), glm::dot(v, t), glm::dot(v, n)}; }
  Vec3 to_world(const Vec3& v) const { return s * v.x + t * v.y + n * v.z; }
};

// The parameters of the glTF metallic-roughness BSDF at one point, after
// textures and vertex colours.
struct GltfBsdfParams {
  Color base_color{1.0};
  double metallic = 1.0;
  double roughness = 1.0;  // perceptual; the microfacet alpha is roughness^2
  double transmission = 0.0;
  double ior = 1.5;
  bool thin = true;  // no volume: transmission does not bend rays (thin-walled)
  double specular = 1.0;  // KHR_materials_specular: scales the dielectric Fresnel (0: none)
};

// The glTF 2.0 metallic-roughness BSDF (the specification's Appendix B):
// mix(dielectric_brdf, metal_brdf, metallic), where the dielectric part
// layers a GGX specular over a mix of a Lambertian diffuse and a (rough)
// dielectric transmission, weighted by `transmission`. Specular is GGX with
// Smith height-correlated masking-shadowing, sampled by visible normals.
// Roughness below a small threshold becomes a delta lobe.
class GltfBsdf {
 public:
  explicit GltfBsdf(const GltfBsdfParams& p);

  Color eval(const Vec3& wo, const Vec3& wi) const;
  double pdf(const Vec3& wo, const Vec3& wi) const;
  // u_lobe picks the lobe, u the direction within it. False when no
  // direction was produced (absorbed / below the surface).
  bool sample(const Vec3& wo, double u_lobe, const Vec2& u, BsdfSample& out) const;
  // The hemispherical reflectance estimate the integrator may use for an
  // albedo pass and Russian roulette (cheap; need not be exact).
  Color albedo() const;
  // True when every lobe is a delta (no light sampling helps).
  bool is_delta() const;

 private:
  struct LobeProbs {
    double refl, diff, diel;
  };
  LobeProbs probs(const Vec3& wo) const;
  // The Fresnel of the reflection lobe (metal and opaque dielectric) at a
  // microfacet cosine c.
  Color reflection_fresnel(double c) const;

  GltfBsdfParams p_;  // further private members are the implementation's
  double alpha_ = 1.0;     // GGX alpha = roughness^2
  double f0_ = 0.04;       // dielectric reflectance at normal incidence
  double w_metal_ = 1.0;   // metallic
  double w_opaque_ = 0.0;  // (1 - metallic)(1 - transmission): specular over diffuse
  double w_trans_ = 0.0;   // (1 - metallic) transmission: the dielectric interface
};

}  // namespace lucent
