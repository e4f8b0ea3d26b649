// GGX and Fresnel: the weak white furnace (Heitz 2014), D's projected-area
// normalisation, visible-normal sampling, Fresnel identities, and the
// shading frame built from a tangent.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/bsdf/bsdf.h"
#include "core/bsdf/fresnel.h"
#include "core/bsdf/microfacet.h"
#include "tests/bsdf/bsdf_test_util.h"

namespace lucent {
namespace {

using test::integrate_bin;
using test::spherical;

// Integrate over the upper hemisphere of wm in slabs of cos theta so that
// narrow peaks near the pole are resolved.
double hemisphere_integral(const std::function<double(const Vec3&)>& f) {
  double sum = 0.0;
  const int slabs = 16;
  for (int k = 0; k < slabs; ++k) {
    double z0 = static_cast<double>(k) / slabs, z1 = static_cast<double>(k + 1) / slabs;
    for (int q = 0; q < 8; ++q)
      sum += integrate_bin(f, z0, z1, q * kPi / 4, (q + 1) * kPi / 4, 1e-9);
  }
  return sum;
}

TEST(Ggx, ProjectedAreaIsOne) {
  for (double alpha : {0.05, 0.1, 0.3, 0.6, 1.0}) {
    Ggx ggx(alpha);
    double v = hemisphere_integral([&](const Vec3& wm) { return ggx.d(wm) * wm.z; });
    std::printf("[furnace] alpha %.2f  int D cos = %.8f\n", alpha, v);
    EXPECT_NEAR(v, 1.0, 1e-3) << alpha;
  }
}

TEST(Ggx, WeakWhiteFurnace) {
  for (double alpha : {0.05, 0.1, 0.3, 0.6, 1.0})
    for (double deg : {0.0, 30.0, 60.0, 80.0, 89.0}) {
      Ggx ggx(alpha);
      Vec3 wo = spherical(radians(deg), 0.7);
      double v = hemisphere_integral([&](const Vec3& wm) {
        return ggx.g1(wo) * ggx.d(wm) * std::max(0.0, glm::dot(wo, wm)) / std::abs(wo.z);
      });
      std::printf("[furnace] alpha %.2f theta %4.1f  int G1 D <wo,wm> / cos = %.8f\n", alpha, deg,
                  v);
      EXPECT_NEAR(v, 1.0, 0.01) << alpha << " " << deg;
    }
}

TEST(Ggx, VisibleNormalsAreVisible) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (double alpha : {0.01, 0.2, 1.0})
    for (double deg : {0.0, 45.0, 89.9}) {
      Ggx ggx(alpha);
      Vec3 wo = spherical(radians(deg), 1.1);
      for (int k = 0; k < 10000; ++k) {
        Vec3 wm = ggx.sample_visible(wo, Vec2(uni(rng), uni(rng)));
        ASSERT_NEAR(glm::length(wm), 1.0, 1e-12);
        ASSERT_GT(wm.z, 0.0);
        ASSERT_GE(glm::dot(wo, wm), -1e-12);
      }
    }
}

TEST(Ggx, SmoothBelowThreshold) {
  EXPECT_TRUE(Ggx(0.0).smooth());
  EXPECT_TRUE(Ggx(5e-4).smooth());
  EXPECT_FALSE(Ggx(2e-3).smooth());
  EXPECT_GE(Ggx(0.0).alpha(), Ggx::kSmoothAlpha);
  EXPECT_TRUE(std::isfinite(Ggx(0.0).d(Vec3(0, 0, 1))));
}

TEST(Ggx, G2IsHeightCorrelated) {
  Ggx ggx(0.5);
  Vec3 wo = spherical(1.0, 0.0), wi = spherical(0.5, 2.0);
  EXPECT_NEAR(ggx.g2(wo, wi), 1.0 / (1.0 + ggx.lambda(wo) + ggx.lambda(wi)), 1e-15);
  // Height-correlated masking-shadowing is at least the uncorrelated product.
  EXPECT_GE(ggx.g2(wo, wi), ggx.g1(wo) * ggx.g1(wi));
  EXPECT_EQ(ggx.g1(Vec3(1, 0, 0)), 0.0);
  EXPECT_NEAR(ggx.g1(Vec3(0, 0, 1)), 1.0, 1e-15);
}

TEST(Fresnel, KnownValues) {
  EXPECT_NEAR(f0_from_ior(1.5), 0.04, 1e-15);
  EXPECT_NEAR(fresnel_dielectric(1.0, 1.5), 0.04, 1e-12);
  EXPECT_NEAR(fresnel_dielectric(-1.0, 1.5), 0.04, 1e-12);
  EXPECT_NEAR(fresnel_dielectric(0.0, 1.5), 1.0, 1e-12);
  EXPECT_NEAR(fresnel_schlick(0.04, 1.0), 0.04, 1e-15);
  EXPECT_NEAR(fresnel_schlick(0.04, 0.0), 1.0, 1e-15);
  // Total internal reflection from inside past the critical angle (41.8 deg).
  EXPECT_EQ(fresnel_dielectric(std::cos(radians(45.0)), 1.0 / 1.5), 1.0);
  EXPECT_LT(fresnel_dielectric(std::cos(radians(40.0)), 1.0 / 1.5), 1.0);
  // Brewster's angle: the parallel polarisation vanishes, F = r_perp^2 / 2.
  double tb = std::atan(1.5);
  double ct = std::cos(kPi / 2 - tb), ci = std::cos(tb);
  double r_perp = (ci - 1.5 * ct) / (ci + 1.5 * ct);
  EXPECT_NEAR(fresnel_dielectric(ci, 1.5), 0.5 * r_perp * r_perp, 1e-12);
}

TEST(Fresnel, SymmetricAcrossTheInterface) {
  for (double deg : {0.0, 20.0, 40.0, 60.0, 85.0}) {
    Vec3 w = spherical(radians(deg), 0.0), t;
    ASSERT_TRUE(refract(w, Vec3(0, 0, 1), 1.5, t));
    // Snell: sin_i = 1.5 sin_t, and the refracted ray points down.
    EXPECT_NEAR(std::sin(radians(deg)), 1.5 * std::sqrt(1.0 - t.z * t.z), 1e-12);
    EXPECT_LT(t.z, 0.0);
    EXPECT_NEAR(glm::length(t), 1.0, 1e-12);
    EXPECT_NEAR(fresnel_dielectric(w.z, 1.5), fresnel_dielectric(t.z, 1.5), 1e-12) << deg;
  }
  Vec3 t;
  EXPECT_FALSE(refract(spherical(radians(50.0), 0.0), Vec3(0, 0, 1), 1.0 / 1.5, t));
}

TEST(Frame, FromNormalTangent) {
  Vec3 n = glm::normalize(Vec3(0.3, -0.5, 0.8));
  Vec3 tangent(1.0, 0.2, 0.1);
  Frame f = Frame::from_normal_tangent(n, tangent);
  EXPECT_NEAR(glm::dot(f.s, f.t), 0.0, 1e-14);
  EXPECT_NEAR(glm::dot(f.s, f.n), 0.0, 1e-14);
  EXPECT_NEAR(glm::length(f.s), 1.0, 1e-14);
  EXPECT_NEAR(glm::length(f.t), 1.0, 1e-14);
  EXPECT_NEAR(glm::dot(glm::cross(f.s, f.t), n), 1.0, 1e-14);
  Vec3 proj = glm::normalize(tangent - n * glm::dot(n, tangent));
  EXPECT_NEAR(glm::dot(f.s, proj), 1.0, 1e-14);
  Vec3 v(0.2, 0.4, -0.7);
  Vec3 back = f.to_world(f.to_local(v));
  EXPECT_NEAR(glm::length(back - v), 0.0, 1e-14);
  // A tangent along the normal (or zero) falls back to any frame.
  Frame g = Frame::from_normal_tangent(n, n * 2.0);
  EXPECT_NEAR(glm::dot(g.s, n), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(g.s), 1.0, 1e-12);
  Frame h = Frame::from_normal_tangent(n, Vec3(std::nan(""), 0, 0));
  EXPECT_NEAR(glm::length(h.s), 1.0, 1e-12);
}

}  // namespace
}  // namespace lucent
