// Tests for Transform: composition order (`a.then(b)` applies a first),
// POV-Ray's rotate <x, y, z> order and handedness, the POV-Ray 4x3 matrix,
// inverses, normals through the inverse transpose, rays and bounds.
#include "core/math/transform.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"

namespace lucent {
namespace {

void expect_vec(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

void expect_mat(const Mat4& a, const Mat4& b, double tol = 1e-12) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tol) << "col " << c << " row " << r;
}

// A matrix written row by row (the way it is printed), into glm's m[col][row].
Mat4 rows(const double (&r)[4][4]) {
  Mat4 m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m[j][i] = r[i][j];
  return m;
}

TEST(Transform, ThenAppliesTheFirstTransformFirst) {
  Transform t = Transform::translate({1, 0, 0}).then(Transform::scale({2, 2, 2}));
  expect_vec(t.point({0, 0, 0}), {2, 0, 0});  // moved, then scaled
  Transform s = Transform::scale({2, 2, 2}).then(Transform::translate({1, 0, 0}));
  expect_vec(s.point({0, 0, 0}), {1, 0, 0});  // scaled, then moved
  // As matrices: a.then(b) = B * A.
  expect_mat(t.matrix(), rows({{2, 0, 0, 2}, {0, 2, 0, 0}, {0, 0, 2, 0}, {0, 0, 0, 1}}));
  expect_mat(s.matrix(), rows({{2, 0, 0, 1}, {0, 2, 0, 0}, {0, 0, 2, 0}, {0, 0, 0, 1}}));
}

TEST(Transform, SingleAxisRotationsMatchPovRay) {
  // POV-Ray: rotate 90*x takes +y to +z, 90*y takes +x to -z, 90*z takes +x to +y.
  expect_vec(Transform::rotate_x(90).point({0, 1, 0}), {0, 0, 1});
  expect_vec(Transform::rotate_x(90).point({0, 0, 1}), {0, -1, 0});
  expect_vec(Transform::rotate_y(90).point({1, 0, 0}), {0, 0, -1});
  expect_vec(Transform::rotate_y(90).point({0, 0, 1}), {1, 0, 0});
  expect_vec(Transform::rotate_z(90).point({1, 0, 0}), {0, 1, 0});
  expect_vec(Transform::rotate_z(90).point({0, 1, 0}), {-1, 0, 0});
  // Multiples of 90 degrees give exact zeros.
  EXPECT_EQ(Transform::rotate_z(90).matrix()[0][0], 0.0);
  EXPECT_EQ(Transform::rotate_y(-270).matrix()[2][2], 0.0);
  EXPECT_EQ(Transform::rotate_x(180).matrix()[1][1], -1.0);
}

TEST(Transform, KnownRotationMatrix) {
  double c = std::cos(radians(30)), s = std::sin(radians(30));
  expect_mat(Transform::rotate_x(30).matrix(),
             rows({{1, 0, 0, 0}, {0, c, -s, 0}, {0, s, c, 0}, {0, 0, 0, 1}}));
  expect_mat(Transform::rotate_y(30).matrix(),
             rows({{c, 0, s, 0}, {0, 1, 0, 0}, {-s, 0, c, 0}, {0, 0, 0, 1}}));
  expect_mat(Transform::rotate_z(30).matrix(),
             rows({{c, -s, 0, 0}, {s, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}));
}

TEST(Transform, RotateVectorIsXThenYThenZ) {
  // x first: +y -> +z, then y: +z -> +x. (y first would leave +y, then x: +z.)
  expect_vec(Transform::rotate({90, 90, 0}).point({0, 1, 0}), {1, 0, 0});
  expect_vec(Transform::rotate({0, 90, 90}).point({1, 0, 0}), {0, 0, -1});
  // The general case against the product Rz * Ry * Rx.
  Vec3 deg(30, 45, 60);
  Mat4 expected = Transform::rotate_z(deg.z).matrix() * Transform::rotate_y(deg.y).matrix() *
                  Transform::rotate_x(deg.x).matrix();
  expect_mat(Transform::rotate(deg).matrix(), expected);
  // rotate is orthonormal: its inverse is its transpose.
  expect_mat(Transform::rotate(deg).inverse_matrix(), glm::transpose(expected));
}

TEST(Transform, RotateAxisAgreesWithTheAxisRotations) {
  expect_mat(Transform::rotate_axis({0, 0, 2}, 37).matrix(), Transform::rotate_z(37).matrix());
  expect_mat(Transform::rotate_axis({1, 0, 0}, -12).matrix(), Transform::rotate_x(-12).matrix());
  // 120 degrees about (1, 1, 1) cycles the axes: x -> y -> z -> x.
  Transform t = Transform::rotate_axis({1, 1, 1}, 120);
  expect_vec(t.point({1, 0, 0}), {0, 1, 0});
  expect_vec(t.point({0, 1, 0}), {0, 0, 1});
  EXPECT_THROW(Transform::rotate_axis({0, 0, 0}, 10), Error);
}

TEST(Transform, PovRayMatrixIsRowVectorForm) {
  // matrix <1,0,0, 0,1,0, 0,0,1, 5,6,7> is translate <5,6,7>.
  Transform t = Transform::pov_matrix({1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 6, 7});
  expect_vec(t.point({1, 1, 1}), {6, 7, 8});
  expect_vec(t.vector({1, 1, 1}), {1, 1, 1});
  // Shear: the second row adds y into x' (p' = p * M).
  Transform shear = Transform::pov_matrix({1, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0});
  expect_vec(shear.point({0, 1, 0}), {1, 1, 0});
  expect_vec(shear.point({1, 0, 0}), {1, 0, 0});
  expect_vec(shear.inverse_point({1, 1, 0}), {0, 1, 0});
  EXPECT_THROW(Transform::pov_matrix({1, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0}), Error);
}

TEST(Transform, InverseUndoesTheTransform) {
  Transform t = Transform::scale({2, -3, 0.5})
                    .then(Transform::rotate({10, 20, 30}))
                    .then(Transform::translate({1, 2, 3}));
  Vec3 p(0.3, -1.7, 4.2);
  expect_vec(t.inverse_point(t.point(p)), p);
  expect_vec(t.inverse().point(t.point(p)), p);
  expect_mat(t.then(t.inverse()).matrix(), Mat4(1.0));
  expect_mat(t.matrix() * t.inverse_matrix(), Mat4(1.0));
  EXPECT_FALSE(t.is_identity());
  EXPECT_TRUE(Transform().is_identity());
  EXPECT_THROW(Transform::scale({1, 0, 1}), Error);
  EXPECT_THROW(Transform::from_matrix(Mat4(0.0)), Error);
}

TEST(Transform, NormalsUseTheInverseTranspose) {
  Transform t = Transform::scale({2, 1, 1});
  // The plane x + y = 0 has normal (1, 1, 0); after scaling x by 2 it is
  // x / 2 + y = 0, normal (0.5, 1, 0), not the scaled (2, 1, 0).
  Vec3 n = t.normal({1, 1, 0});
  expect_vec(glm::normalize(n), glm::normalize(Vec3(0.5, 1, 0)));
  // Still perpendicular to a transformed tangent of the surface.
  Vec3 tangent = t.vector({1, -1, 0});
  EXPECT_NEAR(glm::dot(n, tangent), 0.0, 1e-15);
  // Translation does not move normals.
  expect_vec(Transform::translate({5, 5, 5}).normal({0, 0, 1}), {0, 0, 1});
}

TEST(Transform, InverseRayKeepsTheParameter) {
  Transform t = Transform::scale({2, 2, 2}).then(Transform::translate({10, 0, 0}));
  Ray world{{0, 0, 0}, {1, 0, 0}};
  Ray local = t.inverse_ray(world);
  expect_vec(local.origin, {-5, 0, 0});
  expect_vec(local.direction, {0.5, 0, 0});  // not renormalised
  for (double s : {0.0, 1.5, 7.0}) expect_vec(t.point(local.at(s)), world.at(s));
}

TEST(Transform, BoundsOfTransformedBoxes) {
  Bounds unit{{-1, -1, -1}, {1, 1, 1}};
  Bounds b = Transform::rotate_z(45).bounds(unit);
  double r = std::sqrt(2.0);
  expect_vec(b.lo, {-r, -r, -1});
  expect_vec(b.hi, {r, r, 1});
  Bounds m = Transform::scale({2, 1, 1}).then(Transform::translate({1, 0, 0})).bounds(unit);
  expect_vec(m.lo, {-1, -1, -1});
  expect_vec(m.hi, {3, 1, 1});
  EXPECT_FALSE(Transform::rotate_x(30).bounds(Bounds::infinite()).finite());
  EXPECT_TRUE(Transform::rotate_x(30).bounds(Bounds{}).empty());
}

}  // namespace
}  // namespace lucent
