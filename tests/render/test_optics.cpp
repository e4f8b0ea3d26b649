// Reflection and refraction directions, total internal reflection, and the
// interior stack's index-of-refraction bookkeeping.
#include <gtest/gtest.h>

#include "core/render/interior_stack.h"
#include "core/render/optics.h"

namespace lucent {
namespace {

void expect_vec(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Optics, MirrorReflection) {
  Vec3 d = glm::normalize(Vec3(1.0, -1.0, 0.0));
  expect_vec(reflect_direction(d, {0.0, 1.0, 0.0}), glm::normalize(Vec3(1.0, 1.0, 0.0)));
  // Normal incidence comes straight back.
  expect_vec(reflect_direction({0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}), {0.0, 0.0, -1.0});
}

TEST(Optics, SnellsLawHolds) {
  for (double deg : {0.0, 10.0, 30.0, 45.0, 60.0, 80.0, 89.0}) {
    double a = radians(deg);
    Vec3 d{std::sin(a), -std::cos(a), 0.0};
    Vec3 t;
    ASSERT_TRUE(refract_direction(d, {0.0, 1.0, 0.0}, 1.0 / 1.5, t));
    double sin_t = t.x;  // tangential component of a unit vector
    EXPECT_NEAR(std::sin(a), 1.5 * sin_t, 1e-12) << deg;
    EXPECT_NEAR(glm::length(t), 1.0, 1e-12);
    EXPECT_LT(t.y, 0.0);  // continues through the surface
  }
}

TEST(Optics, TotalInternalReflectionBeyondCriticalAngle) {
  double critical = std::asin(1.0 / 1.5);
  Vec3 t(7.0);
  Vec3 n{0.0, 1.0, 0.0};
  double below = critical - 1e-6, above = critical + 1e-6;
  EXPECT_TRUE(refract_direction({std::sin(below), -std::cos(below), 0.0}, n, 1.5, t));
  t = Vec3(7.0);
  EXPECT_FALSE(refract_direction({std::sin(above), -std::cos(above), 0.0}, n, 1.5, t));
  expect_vec(t, Vec3(7.0), 0.0);  // untouched on TIR
}

TEST(Optics, SeedRefractionFormula) {
  // T = eta D + N (eta cos1 - sqrt(1 + eta^2 (cos1^2 - 1))), checked by hand
  // for D at 45 degrees into glass: eta = 2/3, cos1 = sin1 = 1/sqrt2.
  double c1 = std::sqrt(0.5), eta = 2.0 / 3.0;
  Vec3 d{c1, -c1, 0.0};
  Vec3 t;
  ASSERT_TRUE(refract_direction(d, {0.0, 1.0, 0.0}, eta, t));
  double k = std::sqrt(1.0 + eta * eta * (c1 * c1 - 1.0));
  expect_vec(t, Vec3(eta * c1, -eta * c1 + (eta * c1 - k), 0.0));
}

TEST(InteriorStack, EnteringAndLeavingMedia) {
  MaterialDesc glass_d, water_d;
  glass_d.interior.ior = 1.5;
  water_d.interior.ior = 1.33;
  Material glass(glass_d), water(water_d);
  InteriorRef g{0, &glass}, w{1, &water};
  InteriorStack s;
  EXPECT_DOUBLE_EQ(s.cross(g), 1.0 / 1.5);  // air -> glass
  EXPECT_DOUBLE_EQ(s.cross(w), 1.5 / 1.33);  // glass -> water nested inside it
  EXPECT_DOUBLE_EQ(s.cross(w), 1.33 / 1.5);  // water -> glass
  EXPECT_DOUBLE_EQ(s.cross(g), 1.5);         // glass -> air
  EXPECT_TRUE(s.empty());
  // Overlap: (A (B A) B) -- leaving A while inside B is an ior-1 crossing.
  s.cross(g);
  s.cross(w);
  EXPECT_DOUBLE_EQ(s.cross(g), 1.0);
  EXPECT_DOUBLE_EQ(s.cross(w), 1.33);
  EXPECT_TRUE(s.empty());
}

}  // namespace
}  // namespace lucent
