// Energy: the glTF BSDF's directional albedo (Monte Carlo over sample()
// weights) never exceeds 1 beyond noise; a white rough metal keeps nearly
// all energy at low roughness and loses some at high roughness (single
// scattering only); the smooth (delta) lobes obey the laws of reflection and
// Snell and share energy between R and T exactly once the 1/eta^2 radiance
// scaling of refraction is undone.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/bsdf/bsdf.h"
#include "core/bsdf/fresnel.h"
#include "core/bsdf/lobes.h"
#include "tests/bsdf/bsdf_test_util.h"
#include "tests/bsdf/bsdf_zoo.h"

namespace lucent {
namespace {

struct Albedo {
  Color mean{0.0};
  double stderr_max = 0.0;  // the largest channel's standard error
};

// The mean sample weight. With `undo_eta2`, transmitted weights through a
// volume (ior `ior`) are multiplied back by eta^2, so the figure measures
// energy rather than radiance.
template <typename Sampler>
Albedo directional_albedo(const Sampler& sample, const Vec3& wo, int n, uint64_t seed,
                          bool undo_eta2 = false, double ior = 1.5) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Color sum(0.0), sum2(0.0);
  for (int k = 0; k < n; ++k) {
    BsdfSample s;
    if (!sample(wo, uni(rng), Vec2(uni(rng), uni(rng)), s)) continue;
    Color w = s.weight;
    if (undo_eta2 && s.wi.z * wo.z < 0.0) {
      double etap = wo.z > 0.0 ? ior : 1.0 / ior;
      w *= etap * etap;
    }
    sum += w;
    sum2 += w * w;
  }
  Albedo a;
  a.mean = sum / static_cast<double>(n);
  Color var = sum2 / static_cast<double>(n) - a.mean * a.mean;
  a.stderr_max = std::sqrt(std::max(0.0, max_component(var)) / n);
  return a;
}

auto gltf_sampler(const GltfBsdf& b) {
  return [&b](const Vec3& wo, double uc, const Vec2& u, BsdfSample& s) {
    return b.sample(wo, uc, u, s);
  };
}

TEST(BsdfEnergy, GltfAlbedoNeverExceedsOne) {
  double worst_excess = -1.0;
  std::string worst;
  int cases = 0;
  for (double m : {0.0, 0.5, 1.0})
    for (double r : {0.0, 0.05, 0.2, 0.5, 1.0})
      for (double t : {0.0, 0.5, 1.0})
        for (bool thin : {true, false})
          for (double deg : {0.0, 45.0, 75.0, 89.0, -30.0, -60.0}) {
            if (deg < 0.0 && (thin || t == 0.0)) continue;  // inside only through a volume
            GltfBsdf b(test::gltf_params(Color(1.0), m, r, t, thin));
            Vec3 wo = test::spherical(radians(std::abs(deg)), 0.2);
            if (deg < 0.0) wo.z = -wo.z;
            Albedo a = directional_albedo(gltf_sampler(b), wo, 40000, 17 + cases, !thin);
            ++cases;
            double excess = max_component(a.mean) - 1.0 - 5.0 * a.stderr_max;
            char buf[160];
            std::snprintf(buf, sizeof buf, "m %.1f r %.2f t %.1f %s theta %5.1f: albedo %.4f", m, r,
                          t, thin ? "thin" : "volume", deg, max_component(a.mean));
            if (excess > worst_excess) {
              worst_excess = excess;
              worst = buf;
            }
            EXPECT_LE(excess, 1e-3) << buf << " +- " << a.stderr_max;
          }
  std::printf("[energy] %d cases; closest to the bound: %s\n", cases, worst.c_str());
}

TEST(BsdfEnergy, WhiteMetalLosesEnergyOnlyWhenRough) {
  // Measured with 10^6 samples (seed 5), at normal incidence / 60 degrees:
  //   roughness 0.1: 0.99991 / 0.99977    0.3: 0.99076 / 0.97510
  //   roughness 0.6: 0.82444 / 0.78214    1.0: 0.30676 / 0.45067
  // Single-scattering GGX: at alpha = 1 the normals are cosine-distributed,
  // so from normal incidence half the mirrored directions point below the
  // surface (the pdf integral is 0.51), and G2/G1 masks part of the rest.
  // Cycles' plain GGX loses energy the same way; its Multiscatter GGX not.
  const int n = 1000000;
  for (double deg : {0.0, 60.0}) {
    Vec3 wo = test::spherical(radians(deg), 0.0);
    double previous = 2.0;
    for (double r : {0.1, 0.3, 0.6, 1.0}) {
      GltfBsdf b(test::gltf_params(Color(1.0), 1.0, r, 0.0, true));
      Albedo a = directional_albedo(gltf_sampler(b), wo, n, 5);
      std::printf("[energy] white metal roughness %.1f theta %4.1f: albedo %.5f +- %.5f\n", r, deg,
                  a.mean.x, a.stderr_max);
      EXPECT_LT(a.mean.x, previous + 3.0 * a.stderr_max);  // monotone in roughness
      previous = a.mean.x;
      if (r == 0.1) {
        EXPECT_GT(a.mean.x, 0.998);
      }
      // At alpha = 1 and normal incidence the albedo is analytic: D = 1/pi,
      // G2 = 2 cos_i / (1 + cos_i), so E = int_0^1 c / (1 + c) dc = 1 - ln 2.
      if (r == 1.0) {
        EXPECT_NEAR(a.mean.x, deg == 0.0 ? 1.0 - std::log(2.0) : 0.4507, 2e-3);
      }
    }
  }
}

TEST(BsdfEnergy, RoughDielectricConservesEnergyWhenNearlySmooth) {
  // A white dielectric at roughness 0.1 (alpha 0.01) loses almost nothing
  // once the eta^2 radiance scaling is undone, from either side.
  DielectricLobe lobe(0.01, 1.5, false, Color(1.0));
  auto sampler = [&](const Vec3& wo, double uc, const Vec2& u, BsdfSample& s) {
    return lobe.sample(wo, uc, u, s);
  };
  for (double deg : {0.0, 40.0, 70.0, -20.0, -60.0}) {
    Vec3 wo = test::spherical(radians(std::abs(deg)), 0.5);
    if (deg < 0.0) wo.z = -wo.z;
    Albedo a = directional_albedo(sampler, wo, 200000, 3, true);
    std::printf("[energy] dielectric r 0.1 theta %5.1f: R+T energy %.5f +- %.5f\n", deg, a.mean.x,
                a.stderr_max);
    EXPECT_GT(a.mean.x, 0.995) << deg;
    EXPECT_LT(a.mean.x, 1.0 + 5.0 * a.stderr_max) << deg;
  }
}

TEST(BsdfEnergy, SmoothDielectricDirectionsAndEnergy) {
  const double ior = 1.5;
  GltfBsdf glass(test::gltf_params(Color(1.0), 0.0, 0.0, 1.0, false));
  EXPECT_TRUE(glass.is_delta());
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (double deg : {0.0, 30.0, 60.0, 85.0, -20.0, -41.0, -45.0, -70.0}) {
    Vec3 wo = test::spherical(radians(std::abs(deg)), 0.8);
    if (deg < 0.0) wo.z = -wo.z;
    double etap = wo.z > 0.0 ? ior : 1.0 / ior;
    const int n = 100000;
    int reflected = 0;
    double energy = 0.0;
    for (int k = 0; k < n; ++k) {
      BsdfSample s;
      ASSERT_TRUE(glass.sample(wo, uni(rng), Vec2(uni(rng), uni(rng)), s)) << deg;
      ASSERT_TRUE(s.delta);
      ASSERT_EQ(s.pdf, 0.0);
      if (s.wi.z * wo.z > 0.0) {
        ++reflected;
        ASSERT_EQ(s.lobe, Lobe::Specular);
        // Law of reflection: the mirror image about the normal.
        ASSERT_NEAR(glm::length(s.wi - Vec3(-wo.x, -wo.y, wo.z)), 0.0, 1e-12);
        energy += s.weight.x;
      } else {
        ASSERT_EQ(s.lobe, Lobe::Transmission);
        // Snell: sin_i = etap sin_t, in the plane of incidence, opposite side.
        double sin_i = std::sqrt(1.0 - wo.z * wo.z), sin_t = std::sqrt(1.0 - s.wi.z * s.wi.z);
        ASSERT_NEAR(sin_i, etap * sin_t, 1e-12);
        ASSERT_NEAR(wo.x * s.wi.y - wo.y * s.wi.x, 0.0, 1e-12);
        ASSERT_LE(wo.x * s.wi.x + wo.y * s.wi.y, 1e-12);
        // Radiance convention: transmitted radiance scales by 1 / etap^2.
        ASSERT_NEAR(s.weight.x, 1.0 / (etap * etap), 1e-12);
        energy += s.weight.x * etap * etap;
      }
    }
    double fr = fresnel_dielectric(std::abs(wo.z), etap);
    double frac = static_cast<double>(reflected) / n;
    std::printf("[delta] theta %5.1f: reflected %.4f (Fresnel %.4f), R+T energy %.12f\n", deg, frac,
                fr, energy / n);
    EXPECT_NEAR(frac, fr, 5.0 * std::sqrt(fr * (1.0 - fr) / n) + 1e-9) << deg;
    EXPECT_NEAR(energy / n, 1.0, 1e-12) << deg;
  }
}

TEST(BsdfEnergy, SmoothThinAndPlastic) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  // Thin-walled smooth glass passes light straight through, weights sum to 1.
  GltfBsdf thin(test::gltf_params(Color(1.0), 0.0, 0.0, 1.0, true));
  Vec3 wo = test::spherical(radians(50.0), 0.1);
  double energy = 0.0;
  for (int k = 0; k < 10000; ++k) {
    BsdfSample s;
    ASSERT_TRUE(thin.sample(wo, uni(rng), Vec2(uni(rng), uni(rng)), s));
    if (s.wi.z < 0.0) {
      ASSERT_NEAR(glm::length(s.wi + wo), 0.0, 1e-12);
    }
    energy += s.weight.x;
  }
  EXPECT_NEAR(energy / 10000, 1.0, 1e-12);
  // Smooth white plastic: delta reflection F plus diffuse (1 - F): exactly 1
  // in expectation.
  GltfBsdf plastic(test::gltf_params(Color(1.0), 0.0, 0.0, 0.0, true));
  EXPECT_FALSE(plastic.is_delta());
  for (double deg : {0.0, 60.0, 88.0}) {
    Albedo a =
        directional_albedo(gltf_sampler(plastic), test::spherical(radians(deg), 0.0), 200000, 21);
    std::printf("[energy] smooth white plastic theta %4.1f: %.5f +- %.5f\n", deg, a.mean.x,
                a.stderr_max);
    EXPECT_NEAR(a.mean.x, 1.0, 5.0 * a.stderr_max + 1e-9) << deg;
  }
}

}  // namespace
}  // namespace lucent
