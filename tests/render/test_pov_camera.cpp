// Tests for resolve_pov_camera: POV-Ray 3.7 camera vectors worked out by hand
// for defaults, angle, look_at (lengths, handedness, sky), orthographic sizing
// and camera transforms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"
#include "core/desc/pov_camera.h"

namespace lucent {
namespace {

void expect_vec(const Vec3& got, const Vec3& want, double tol = 1e-12) {
  EXPECT_NEAR(got.x, want.x, tol) << "x";
  EXPECT_NEAR(got.y, want.y, tol) << "y";
  EXPECT_NEAR(got.z, want.z, tol) << "z";
}

TEST(PovCamera, DefaultsAreUnchanged) {
  CameraDesc c = resolve_pov_camera(PovCameraParams{});
  EXPECT_EQ(c.kind, CameraDesc::Kind::Perspective);
  expect_vec(c.location, {0, 0, 0});
  expect_vec(c.direction, {0, 0, 1});
  expect_vec(c.right, {1.33, 0, 0});
  expect_vec(c.up, {0, 1, 0});
}

TEST(PovCamera, AngleSetsDirectionLengthFromRight) {
  PovCameraParams p;
  p.angle = 90.0;
  // |direction| = |right| / tan(45 deg) / 2 = 0.665
  expect_vec(resolve_pov_camera(p).direction, {0, 0, 0.665});

  p.right = Vec3(4.0 / 3.0, 0, 0);
  p.angle = 60.0;
  p.direction = {0, 0, 7};  // only its direction survives
  // (4/3) / tan(30 deg) / 2 = (2/3) * sqrt(3)
  expect_vec(resolve_pov_camera(p).direction, {0, 0, 2.0 / 3.0 * std::sqrt(3.0)});
}

TEST(PovCamera, AngleZeroIsIgnored) {
  PovCameraParams p;
  p.direction = {0, 0, 3};
  p.angle = 0.0;
  expect_vec(resolve_pov_camera(p).direction, {0, 0, 3});
}

TEST(PovCamera, LookAtStraightAheadKeepsFrame) {
  CameraDesc c = pov_look_at_camera({0, 0, -5}, {0, 0, 0});
  expect_vec(c.location, {0, 0, -5});
  expect_vec(c.direction, {0, 0, 1});
  expect_vec(c.right, {1.33, 0, 0});
  expect_vec(c.up, {0, 1, 0});
}

TEST(PovCamera, LookAtFromTheSide) {
  // Looking along -x: right = sky x dir = (0,1,0) x (-1,0,0) = (0,0,1).
  CameraDesc c = pov_look_at_camera({5, 0, 0}, {0, 0, 0});
  expect_vec(c.direction, {-1, 0, 0});
  expect_vec(c.right, {0, 0, 1.33});
  expect_vec(c.up, {0, 1, 0});
}

TEST(PovCamera, LookAtDownwardTiltsUp) {
  // to target (0,-3,4): dir (0,-0.6,0.8); right = (0.8,0,0) normalised;
  // up = dir x (1,0,0) = (0,0.8,0.6).
  CameraDesc c = pov_look_at_camera({0, 3, -4}, {0, 0, 0});
  expect_vec(c.direction, {0, -0.6, 0.8});
  expect_vec(c.right, {1.33, 0, 0});
  expect_vec(c.up, {0, 0.8, 0.6});
}

TEST(PovCamera, LookAtKeepsDirectionAndUpLengths) {
  PovCameraParams p;
  p.location = {0, 0, -5};
  p.direction = {0, 0, 2};
  p.up = Vec3(0, 2, 0);
  p.look_at = Vec3(3, 0, -1);  // (3,0,4) from the location: unit (0.6,0,0.8)
  CameraDesc c = resolve_pov_camera(p);
  expect_vec(c.direction, {1.2, 0, 1.6});
  expect_vec(c.right, {0.8 * 1.33, 0, -0.6 * 1.33});
  expect_vec(c.up, {0, 2, 0});
}

TEST(PovCamera, LookAtKeepsRightHandedness) {
  // A right-handed frame (right = -x) stays right-handed after look_at.
  PovCameraParams p;
  p.location = {5, 0, 0};
  p.right = Vec3(-1.33, 0, 0);
  p.look_at = Vec3(0, 0, 0);
  CameraDesc c = resolve_pov_camera(p);
  expect_vec(c.direction, {-1, 0, 0});
  expect_vec(c.right, {0, 0, -1.33});
  expect_vec(c.up, {0, 1, 0});
}

TEST(PovCamera, AngleThenLookAt) {
  // angle 60 with right 4/3: |direction| = 2/sqrt(3), kept through look_at.
  CameraDesc c = pov_look_at_camera({0, 1, -3}, {0, 1, 0}, 60.0, {4.0 / 3.0, 0, 0});
  expect_vec(c.direction, {0, 0, 2.0 / std::sqrt(3.0)});
  expect_vec(c.right, {4.0 / 3.0, 0, 0});
  expect_vec(c.up, {0, 1, 0});
}

TEST(PovCamera, SkyRollsTheFrame) {
  // sky +x: right = (1,0,0) x (0,0,1) = (0,-1,0); up = dir x right = (1,0,0).
  PovCameraParams p;
  p.sky = {1, 0, 0};
  p.look_at = Vec3(0, 0, 1);
  CameraDesc c = resolve_pov_camera(p);
  expect_vec(c.direction, {0, 0, 1});
  expect_vec(c.right, {0, -1.33, 0});
  expect_vec(c.up, {1, 0, 0});
}

TEST(PovCamera, SkyWithoutLookAtDoesNothing) {
  PovCameraParams p;
  p.sky = {1, 0, 0};
  CameraDesc c = resolve_pov_camera(p);
  expect_vec(c.right, {1.33, 0, 0});
  expect_vec(c.up, {0, 1, 0});
}

TEST(PovCamera, LookAtAlongSkyKeepsGivenRight) {
  // sky x dir vanishes: the right vector stays (1.33,0,0); up = (0,1,0) x (1,0,0).
  CameraDesc c = pov_look_at_camera({0, 0, 0}, {0, 5, 0});
  expect_vec(c.direction, {0, 1, 0});
  expect_vec(c.right, {1.33, 0, 0});
  expect_vec(c.up, {0, 0, -1});
}

TEST(PovCamera, CameraTransformsApplyLast) {
  PovCameraParams p;
  p.location = {0, 0, -5};
  p.look_at = Vec3(0, 0, 0);
  p.transform = Transform::scale({2, 1, 1}).then(Transform::translate({1, 2, 3}));
  CameraDesc c = resolve_pov_camera(p);
  expect_vec(c.location, {1, 2, -2});
  expect_vec(c.direction, {0, 0, 1});
  expect_vec(c.right, {2.66, 0, 0});
  expect_vec(c.up, {0, 1, 0});
}

TEST(PovCamera, CameraRotationTurnsAllVectors) {
  PovCameraParams p;
  p.location = {0, 0, -5};
  p.transform = Transform::rotate_y(90.0);
  CameraDesc c = resolve_pov_camera(p);
  Transform r = Transform::rotate_y(90.0);
  expect_vec(c.location, r.point({0, 0, -5}));
  expect_vec(c.direction, r.vector({0, 0, 1}));
  expect_vec(c.right, r.vector({1.33, 0, 0}));
  expect_vec(c.up, {0, 1, 0});
}

TEST(PovCamera, OrthographicDefaultsFrameTheLookAtDistance) {
  PovCameraParams p;
  p.orthographic = true;
  p.location = {0, 0, -10};
  p.look_at = Vec3(0, 0, 0);
  CameraDesc c = resolve_pov_camera(p);
  EXPECT_EQ(c.kind, CameraDesc::Kind::Orthographic);
  expect_vec(c.right, {13.3, 0, 0}, 1e-9);
  expect_vec(c.up, {0, 10, 0}, 1e-9);
}

TEST(PovCamera, OrthographicWithoutLookAtUsesStoredLookAt) {
  // POV-Ray's stored look_at is <0,0,1>: distance 3 from <0,0,-2>.
  PovCameraParams p;
  p.orthographic = true;
  p.location = {0, 0, -2};
  CameraDesc c = resolve_pov_camera(p);
  expect_vec(c.right, {3.99, 0, 0}, 1e-9);
  expect_vec(c.up, {0, 3, 0}, 1e-9);
}

TEST(PovCamera, OrthographicGivenRightIsKept) {
  PovCameraParams p;
  p.orthographic = true;
  p.location = {0, 0, -10};
  p.right = Vec3(8, 0, 0);
  p.look_at = Vec3(0, 0, 0);
  CameraDesc c = resolve_pov_camera(p);
  expect_vec(c.right, {8, 0, 0});
  expect_vec(c.up, {0, 1, 0});
}

TEST(PovCamera, OrthographicAngleSizesEvenWithRight) {
  // right 4, angle 90: |direction| = 4 / 1 / 2 = 2; then scaled by 10 / 2.
  PovCameraParams p;
  p.orthographic = true;
  p.location = {0, 0, -10};
  p.right = Vec3(4, 0, 0);
  p.angle = 90.0;
  p.look_at = Vec3(0, 0, 0);
  CameraDesc c = resolve_pov_camera(p);
  expect_vec(c.direction, {0, 0, 2}, 1e-12);
  expect_vec(c.right, {20, 0, 0}, 1e-9);
  expect_vec(c.up, {0, 5, 0}, 1e-9);
}

TEST(PovCamera, BadInputsThrow) {
  PovCameraParams p;
  p.angle = -1.0;
  EXPECT_THROW(resolve_pov_camera(p), Error);
  p.angle = 180.0;
  EXPECT_THROW(resolve_pov_camera(p), Error);
  PovCameraParams q;
  q.location = {1, 2, 3};
  q.look_at = Vec3(1, 2, 3);
  EXPECT_THROW(resolve_pov_camera(q), Error);
}

}  // namespace
}  // namespace lucent
