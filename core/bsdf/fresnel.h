// Fresnel reflectance: Schlick's approximation (the glTF 2.0 model uses it,
// with F0 from the ior for dielectrics and the base colour for metals), the
// exact unpolarised dielectric formula (for refraction through a volume),
// and the reflection / refraction directions. Pure math on local directions.
#pragma once

#include "core/math/types.h"

namespace lucent {

// (1 - cos)^5, with cos clamped to [0, 1].
double schlick_weight(double cos_theta);
double fresnel_schlick(double f0, double cos_theta);
Color fresnel_schlick(const Color& f0, double cos_theta);

// Reflectance at normal incidence of an interface with relative ior `ior`:
// ((ior - 1) / (ior + 1))^2 (0.04 for ior 1.5).
double f0_from_ior(double ior);

// Exact Fresnel reflectance of a dielectric interface for unpolarised light.
// cos_i is the cosine of the incident direction with the normal; eta the
// relative ior eta_t / eta_i seen from the side the normal points into. A
// negative cos_i means the light arrives from the other side (eta inverts).
// Total internal reflection gives 1.
double fresnel_dielectric(double cos_i, double eta);

// Mirror of w about the unit normal n (both pointing away from the surface).
inline Vec3 reflect(const Vec3& w, const Vec3& n) {
  return -w + 2.0 * glm::dot(w, n) * n;
}

// Refraction of w (pointing away from the surface, on n's side) through an
// interface with relative ior eta = eta_t / eta_i. False on total internal
// reflection. The result points away from the surface on the other side.
bool refract(const Vec3& w, const Vec3& n, double eta, Vec3& wt);

}  // namespace lucent
