// Consistency of eval / pdf / sample: for non-delta samples weight equals
// f |cos| / pdf and eval() / pdf() at the sampled direction reproduce the
// returned f and pdf; the pdf integrates to at most 1 (exactly 1 for
// Lambert, which never loses a sample); reflection is reciprocal.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "tests/bsdf/bsdf_test_util.h"
#include "tests/bsdf/bsdf_zoo.h"

namespace lucent {
namespace {

using test::AnyBsdf;

double rel_diff(const Color& a, const Color& b) {
  double scale = std::max({max_component(glm::abs(a)), max_component(glm::abs(b)), 1e-300});
  return max_component(glm::abs(a - b)) / scale;
}

Vec3 random_dir(std::mt19937_64& rng, bool allow_below) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  double z = allow_below ? 2.0 * uni(rng) - 1.0 : uni(rng);
  z = std::clamp(z, -0.999, 0.999);
  if (std::abs(z) < 1e-3) z = 1e-3;
  return test::from_z_phi(z, 2.0 * kPi * uni(rng));
}

TEST(BsdfConsistency, SampleAgreesWithEvalAndPdf) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (const AnyBsdf& b : test::rough_bsdfs()) {
    int produced = 0;
    double worst_w = 0.0, worst_f = 0.0, worst_pdf = 0.0;
    for (int k = 0; k < 20000; ++k) {
      Vec3 wo = random_dir(rng, true);
      BsdfSample s;
      if (!b.sample(wo, uni(rng), Vec2(uni(rng), uni(rng)), s)) continue;
      ASSERT_FALSE(s.delta) << b.name;
      ASSERT_NEAR(glm::length(s.wi), 1.0, 1e-9) << b.name;
      ASSERT_GT(s.pdf, 0.0) << b.name;
      ++produced;
      Color w = s.f * std::abs(s.wi.z) / s.pdf;
      worst_w = std::max(worst_w, rel_diff(w, s.weight));
      worst_f = std::max(worst_f, rel_diff(b.eval(wo, s.wi), s.f));
      worst_pdf = std::max(worst_pdf, std::abs(b.pdf(wo, s.wi) - s.pdf) / s.pdf);
      if (b.reflection_only) {
        ASSERT_GT(s.wi.z * wo.z, 0.0) << b.name;
      }
    }
    std::printf("[consistency] %-40s produced %5d  max rel err: weight %.1e f %.1e pdf %.1e\n",
                b.name.c_str(), produced, worst_w, worst_f, worst_pdf);
    EXPECT_GT(produced, 10000) << b.name;
    EXPECT_LT(worst_w, 1e-9) << b.name;
    EXPECT_LT(worst_f, 1e-6) << b.name;
    EXPECT_LT(worst_pdf, 1e-6) << b.name;
  }
}

TEST(BsdfConsistency, PdfIntegratesToAtMostOne) {
  for (const AnyBsdf& b : test::rough_bsdfs())
    for (double deg : {15.0, 70.0}) {
      Vec3 wo = test::spherical(radians(deg), 0.4);
      double total = 0.0;
      const int nz = 16, np = 16;
      for (int iz = 0; iz < nz; ++iz)
        for (int ip = 0; ip < np; ++ip)
          total += test::integrate_bin([&](const Vec3& wi) { return b.pdf(wo, wi); },
                                       -1.0 + 2.0 * iz / nz, -1.0 + 2.0 * (iz + 1) / nz,
                                       2 * kPi * ip / np, 2 * kPi * (ip + 1) / np, 1e-9);
      std::printf("[pdf integral] %-40s theta %4.1f  %.6f\n", b.name.c_str(), deg, total);
      EXPECT_LE(total, 1.0 + 1e-4) << b.name;
      if (b.name == "lambert") {
        EXPECT_NEAR(total, 1.0, 1e-6);
      }
    }
}

TEST(BsdfConsistency, ReflectionIsReciprocal) {
  std::vector<AnyBsdf> v;
  v.push_back(test::wrap("lambert", std::make_shared<LambertLobe>()));
  for (double r : {0.2, 0.7})
    v.push_back(
        test::wrap("conductor", std::make_shared<ConductorLobe>(r * r, Color(0.9, 0.6, 0.3))));
  v.push_back(test::wrap("dielectric_volume",
                         std::make_shared<DielectricLobe>(0.25, 1.5, false, Color(1.0))));
  v.push_back(
      test::wrap("dielectric_thin", std::make_shared<DielectricLobe>(0.25, 1.5, true, Color(1.0))));
  v.push_back(test::wrap(
      "gltf_metal",
      std::make_shared<GltfBsdf>(test::gltf_params(Color(0.9, 0.6, 0.3), 1.0, 0.5, 0.0, true)),
      true));
  std::mt19937_64 rng(5);
  for (const AnyBsdf& b : v) {
    double worst = 0.0;
    for (int k = 0; k < 5000; ++k) {
      Vec3 wo = random_dir(rng, true), wi = random_dir(rng, false);
      if (wo.z < 0.0) wi.z = -wi.z;  // reflection: the same side
      Color a = b.eval(wo, wi), c = b.eval(wi, wo);
      if (max_component(a) > 0.0 || max_component(c) > 0.0) worst = std::max(worst, rel_diff(a, c));
    }
    std::printf("[reciprocity] %-20s max rel diff %.1e\n", b.name.c_str(), worst);
    EXPECT_LT(worst, 1e-9) << b.name;
  }
  // Thin-walled transmission is reciprocal too (the mirrored BRDF).
  DielectricLobe thin(0.25, 1.5, true, Color(1.0));
  for (int k = 0; k < 1000; ++k) {
    Vec3 wo = random_dir(rng, false), wi = random_dir(rng, false);
    wi.z = -wi.z;
    Color a = thin.eval(wo, wi), c = thin.eval(wi, wo);
    EXPECT_LT(rel_diff(a, c), 1e-9);
  }
}

TEST(BsdfConsistency, DegenerateInputsGiveNothing) {
  GltfBsdf b(test::gltf_params(Color(0.5), 0.0, 0.5, 0.5, false));
  BsdfSample s;
  EXPECT_FALSE(b.sample(Vec3(1, 0, 0), 0.5, Vec2(0.5), s));
  EXPECT_EQ(max_component(b.eval(Vec3(1, 0, 0), Vec3(0, 0, 1))), 0.0);
  EXPECT_EQ(b.pdf(Vec3(0, 0, 1), Vec3(1, 0, 0)), 0.0);
  // Out-of-range parameters are clamped, not propagated as NaN.
  GltfBsdfParams p =
      test::gltf_params(Color(-1.0, 2.0, std::nan("")), 3.0, -1.0, std::nan(""), true);
  p.ior = std::nan("");
  GltfBsdf c(p);
  Color f = c.eval(Vec3(0, 0.6, 0.8), Vec3(0, -0.6, 0.8));
  EXPECT_TRUE(is_finite(f));
  EXPECT_TRUE(is_finite(c.albedo()));
}

}  // namespace
}  // namespace lucent
