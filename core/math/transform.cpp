// Transform construction; see transform.h for the conventions.
#include "core/math/transform.h"

#include <cmath>

#include "core/base/error.h"

namespace lucent {

Transform Transform::from_matrix(const Mat4& m) {
  double det = glm::determinant(m);
  if (!std::isfinite(det) || std::abs(det) < 1e-300) throw Error("singular transform matrix");
  return {m, glm::inverse(m)};
}

Transform Transform::translate(const Vec3& t) {
  Mat4 m(1.0), inv(1.0);
  m[3] = Vec4(t, 1.0);
  inv[3] = Vec4(-t, 1.0);
  return {m, inv};
}

Transform Transform::scale(const Vec3& s) {
  if (s.x == 0.0 || s.y == 0.0 || s.z == 0.0) throw Error("scale by zero");
  Mat4 m(1.0), inv(1.0);
  for (int i = 0; i < 3; ++i) {
    m[i][i] = s[i];
    inv[i][i] = 1.0 / s[i];
  }
  return {m, inv};
}

// Rotation matrices with exact zeros at multiples of 90 degrees, so that
// `rotate 90*y` leaves no 6e-17 residue in the matrix.
static void exact_sin_cos(double degrees, double& s, double& c) {
  double q = degrees / 90.0;
  if (q == std::floor(q)) {
    long k = static_cast<long>(std::fmod(std::fmod(q, 4.0) + 4.0, 4.0));
    static const double sines[4] = {0, 1, 0, -1};
    static const double cosines[4] = {1, 0, -1, 0};
    s = sines[k];
    c = cosines[k];
    return;
  }
  s = std::sin(radians(degrees));
  c = std::cos(radians(degrees));
}

static Transform rotation(int axis, double degrees) {
  double s, c;
  exact_sin_cos(degrees, s, c);
  int a = (axis + 1) % 3, b = (axis + 2) % 3;
  Mat4 m(1.0);
  // glm is column-major: m[col][row]. Coordinates: a' = a c - b s, b' = a s + b c.
  m[a][a] = c;
  m[b][a] = -s;
  m[a][b] = s;
  m[b][b] = c;
  return {m, glm::transpose(m)};
}

Transform Transform::rotate_x(double degrees) { return rotation(0, degrees); }
Transform Transform::rotate_y(double degrees) { return rotation(1, degrees); }
Transform Transform::rotate_z(double degrees) { return rotation(2, degrees); }

Transform Transform::rotate(const Vec3& d) {
  return rotate_x(d.x).then(rotate_y(d.y)).then(rotate_z(d.z));
}

Transform Transform::rotate_axis(const Vec3& axis, double degrees) {
  double len = glm::length(axis);
  if (!(len > 0.0)) throw Error("rotation about a zero axis");
  Vec3 u = axis / len;
  double s, c;
  exact_sin_cos(degrees, s, c);
  double t = 1.0 - c;
  Mat4 m(1.0);
  // Rodrigues' rotation matrix, written row by row into glm's m[col][row].
  double r[3][3] = {{t * u.x * u.x + c, t * u.x * u.y - s * u.z, t * u.x * u.z + s * u.y},
                    {t * u.x * u.y + s * u.z, t * u.y * u.y + c, t * u.y * u.z - s * u.x},
                    {t * u.x * u.z - s * u.y, t * u.y * u.z + s * u.x, t * u.z * u.z + c}};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) m[col][row] = r[row][col];
  return {m, glm::transpose(m)};
}

Transform Transform::pov_matrix(const std::array<double, 12>& v) {
  // Row-vector p' = p * M equals column-vector p' = M^T p; glm's m[c][r] is
  // therefore POV-Ray's M[c][r] directly.
  Mat4 m(1.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = v[i * 3 + j];
  return from_matrix(m);
}

Bounds Transform::bounds(const Bounds& local) const {
  if (local.empty()) return local;
  if (!local.finite()) return Bounds::infinite();
  Bounds out;
  for (int i = 0; i < 8; ++i) out.extend(point(local.corner(i)));
  return out;
}

}  // namespace lucent
