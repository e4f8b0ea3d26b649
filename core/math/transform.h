// Affine transforms with their inverse, composed in POV-Ray's order: each new
// transform applies after the ones already there (`a.then(b)` = first a, then b).
// POV-Ray rotations are in degrees about x, then y, then z; a POV-Ray 4x3
// `matrix` is row-vector form (p' = [x y z 1] * M).
#pragma once

#include <array>

#include "core/math/bounds.h"
#include "core/math/ray.h"
#include "core/math/types.h"

namespace lucent {

class Transform {
 public:
  Transform() = default;  // identity
  Transform(const Mat4& m, const Mat4& inverse) : m_(m), inv_(inverse) {}
  static Transform from_matrix(const Mat4& m);  // throws Error when singular

  static Transform translate(const Vec3& t);
  static Transform scale(const Vec3& s);  // throws Error on a zero component
  static Transform rotate_x(double degrees);
  static Transform rotate_y(double degrees);
  static Transform rotate_z(double degrees);
  // POV-Ray `rotate <x, y, z>`: about x first, then y, then z.
  static Transform rotate(const Vec3& degrees);
  // Rotation about an arbitrary axis (right-hand rule in coordinates).
  static Transform rotate_axis(const Vec3& axis, double degrees);
  // POV-Ray `matrix <m00,m01,m02, m10,m11,m12, m20,m21,m22, m30,m31,m32>`.
  static Transform pov_matrix(const std::array<double, 12>& m);

  // This transform followed by `next`.
  Transform then(const Transform& next) const { return {next.m_ * m_, inv_ * next.inv_}; }
  Transform inverse() const { return {inv_, m_}; }

  Vec3 point(const Vec3& p) const { return Vec3(m_ * Vec4(p, 1.0)); }
  Vec3 vector(const Vec3& v) const { return Vec3(m_ * Vec4(v, 0.0)); }
  // Normals go through the inverse transpose; the result is not normalised.
  Vec3 normal(const Vec3& n) const { return Vec3(glm::transpose(inv_) * Vec4(n, 0.0)); }
  Vec3 inverse_point(const Vec3& p) const { return Vec3(inv_ * Vec4(p, 1.0)); }
  Vec3 inverse_vector(const Vec3& v) const { return Vec3(inv_ * Vec4(v, 0.0)); }
  // World ray into local space; the direction is not renormalised, so t is shared.
  Ray inverse_ray(const Ray& r) const { return {inverse_point(r.origin), inverse_vector(r.direction)}; }
  Bounds bounds(const Bounds& local) const;  // bounds of the 8 transformed corners

  const Mat4& matrix() const { return m_; }
  const Mat4& inverse_matrix() const { return inv_; }
  bool is_identity() const { return m_ == Mat4(1.0); }

 private:
  Mat4 m_{1.0};
  Mat4 inv_{1.0};
};

}  // namespace lucent
