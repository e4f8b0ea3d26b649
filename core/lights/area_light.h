// AreaLight: a one-sided rectangle or ellipse (disk) light of uniform
// radiance, Blender's area light in Cycles' units (pbr_desc.h): centred at
// `position`, emitting radiance `intensity` W/(m^2 sr) into the half-space
// that `direction` points to, size.x along axis_u and size.y along
// direction x axis_u. Its power is pi * L * area.
//
// Rectangles are sampled uniformly in the solid angle they subtend (Urena,
// Fajardo and King, "An Area-Preserving Parametrization for Spherical
// Rectangles", EGSR 2013: pdf = 1 / solid angle), which stays noiseless for
// a receiver close to a big light; where the light subtends under 1e-3 sr
// (far away: there both are alike) and for disks, sampling is uniform over
// the area, converted to solid angle (pdf = d^2 / (cos_light * area)).
// hit() answers the same pdf for a direction found by a BSDF sample, so the
// path tracer can weigh the two with multiple importance sampling. A light is not an occluder: shadow and
// camera rays pass through it.
#pragma once

#include "core/math/ray.h"
#include "core/math/types.h"
#include "core/desc/pbr_desc.h"

namespace lucent {

class AreaLight {
 public:
  AreaLight() = default;
  // Throws Error on a zero or non-finite size, an axis_u that is zero or not
  // perpendicular to direction, or a negative or non-finite radiance.
  explicit AreaLight(const PhysicalLightDesc& d);

  // A point on the light seen from p: the unit direction toward it, its
  // distance, the radiance arriving and the solid-angle pdf. False when p
  // is behind the light (or on its plane).
  bool sample(const Vec3& p, const Vec2& u, Vec3& wi, double& distance, Color& radiance,
              double& pdf) const;
  // The light's emitting face met by `ray` (unit direction) before tmax:
  // the distance, the radiance and the pdf sample() has for that direction.
  bool hit(const Ray& ray, double tmax, double& t, Color& radiance, double& pdf) const;

  double area() const { return area_; }
  const Color& radiance() const { return radiance_; }
  const Vec3& center() const { return center_; }
  const Vec3& normal() const { return normal_; }
  const Vec3& axis_u() const { return u_; }
  const Vec3& axis_v() const { return v_; }
  bool disk() const { return disk_; }

 private:
  // The spherical rectangle seen from p (rectangles only); `solid_angle`
  // is 0 where area sampling is used instead.
  struct SphericalRect {
    Vec3 o, x, y, z;
    double z0, x0, y0, x1, y1, b0, b1, k, solid_angle;
  };
  SphericalRect spherical_rect(const Vec3& p) const;
  // The solid-angle pdf of the direction to q (on the light) from p.
  double pdf_to(const Vec3& p, const Vec3& q, const Vec3& wi) const;

  bool disk_ = false;
  Vec3 center_{0.0};
  Vec3 normal_{0.0, 0.0, -1.0};  // unit, the side light leaves from
  Vec3 u_{1.0, 0.0, 0.0}, v_{0.0, 1.0, 0.0};  // unit, in the light's plane
  double half_u_ = 0.5, half_v_ = 0.5;        // half extents (semi-axes for a disk)
  double area_ = 1.0;
  Color radiance_{1.0};
};

// Concentric map of the unit square onto the unit disk (Shirley and Chiu):
// uniform in area, low distortion.
Vec2 concentric_disk(const Vec2& u);

}  // namespace lucent
