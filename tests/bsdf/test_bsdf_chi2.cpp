// Chi-square goodness-of-fit of every BSDF's sample() against its pdf():
// 10^6 samples binned over (cos theta, phi) on the whole sphere, expected
// counts from integrating pdf() per bin (adaptive Simpson), bins expecting
// fewer than 5 pooled, significance 0.01 with the Sidak correction over all
// the cases of this file. Deterministic seed.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "core/bsdf/bsdf.h"
#include "core/bsdf/lobes.h"
#include "tests/bsdf/bsdf_test_util.h"

namespace lucent {
namespace {

using test::spherical;

struct Case {
  std::string name;
  Vec3 wo;
  std::function<bool(const Vec3&, double, const Vec2&, Vec3&)> sample;
  std::function<double(const Vec3&, const Vec3&)> pdf;
};

std::string angle_name(double deg, bool inside) {
  return std::string(inside ? "in" : "out") + std::to_string(static_cast<int>(deg));
}

Vec3 incident(double deg, bool inside) {
  Vec3 w = spherical(radians(deg), 0.3);
  if (inside) w.z = -w.z;
  return w;
}

// A case for any lobe, whether or not its sample() takes a lobe-choice
// number before the direction numbers (dielectrics and the full BSDF do).
template <class L>
Case lobe_case(std::string name, const Vec3& wo, std::shared_ptr<L> lobe) {
  Case c{std::move(name), wo, nullptr, nullptr};
  c.sample = [lobe](const Vec3& o, double uc, const Vec2& u, Vec3& wi) {
    BsdfSample s;
    bool ok;
    if constexpr (requires { lobe->sample(o, uc, u, s); })
      ok = lobe->sample(o, uc, u, s);
    else
      ok = lobe->sample(o, u, s);
    if (ok) wi = s.wi;
    return ok;
  };
  c.pdf = [lobe](const Vec3& o, const Vec3& wi) { return lobe->pdf(o, wi); };
  return c;
}

std::vector<Case> make_cases() {
  std::vector<Case> cases;
  // Lambert.
  {
    auto lobe = std::make_shared<LambertLobe>();
    for (auto [deg, inside] : std::vector<std::pair<double, bool>>{{30.0, false}, {80.0, true}})
      cases.push_back(lobe_case("lambert_" + angle_name(deg, inside), incident(deg, inside), lobe));
  }
  // GGX conductor.
  for (double rough : {0.1, 0.3, 0.7, 1.0}) {
    auto lobe = std::make_shared<ConductorLobe>(rough * rough, Color(0.9, 0.6, 0.3));
    for (double deg : {20.0, 70.0})
      cases.push_back(lobe_case("conductor_r" + std::to_string(static_cast<int>(rough * 100)) +
                                    "_" + angle_name(deg, false),
                                incident(deg, false), lobe));
  }
  // Rough dielectric (volumetric, ior 1.5), from outside and inside (60
  // degrees inside is past the critical angle of 41.8), and thin-walled.
  for (double rough : {0.2, 0.5}) {
    auto lobe = std::make_shared<DielectricLobe>(rough * rough, 1.5, false, Color(1.0));
    for (auto [deg, inside] : std::vector<std::pair<double, bool>>{
             {30.0, false}, {75.0, false}, {30.0, true}, {60.0, true}})
      cases.push_back(lobe_case("dielectric_r" + std::to_string(static_cast<int>(rough * 100)) +
                                    "_" + angle_name(deg, inside),
                                incident(deg, inside), lobe));
  }
  {
    auto lobe = std::make_shared<DielectricLobe>(0.4 * 0.4, 1.5, true, Color(0.8));
    for (auto [deg, inside] : std::vector<std::pair<double, bool>>{{45.0, false}, {45.0, true}})
      cases.push_back(
          lobe_case("thin_dielectric_r40_" + angle_name(deg, inside), incident(deg, inside), lobe));
  }
  // The full glTF BSDF: (metallic, roughness, transmission, thin).
  struct G {
    double m, r, t;
    bool thin;
  };
  for (G g : {G{0.0, 0.5, 0.0, true}, G{0.0, 1.0, 0.0, true}, G{0.5, 0.3, 0.0, true},
              G{1.0, 0.2, 0.0, true}, G{0.0, 0.4, 1.0, false}, G{0.0, 0.6, 0.5, false},
              G{0.3, 0.5, 0.7, true}}) {
    GltfBsdfParams p;
    p.base_color = Color(0.8, 0.5, 0.2);
    p.metallic = g.m;
    p.roughness = g.r;
    p.transmission = g.t;
    p.thin = g.thin;
    auto bsdf = std::make_shared<GltfBsdf>(p);
    char buf[64];
    std::snprintf(buf, sizeof buf, "gltf_m%02d_r%02d_t%02d_%s", static_cast<int>(g.m * 10),
                  static_cast<int>(g.r * 10), static_cast<int>(g.t * 10),
                  g.thin ? "thin" : "volume");
    std::vector<std::pair<double, bool>> angles{{10.0, false}, {60.0, false}, {85.0, false}};
    if (!g.thin && g.t > 0.0) angles.push_back({50.0, true});
    for (auto [deg, inside] : angles)
      cases.push_back(
          lobe_case(std::string(buf) + "_" + angle_name(deg, inside), incident(deg, inside), bsdf));
  }
  return cases;
}

const std::vector<Case>& all_cases() {
  static const std::vector<Case> cases = make_cases();
  return cases;
}

class Chi2 : public ::testing::TestWithParam<int> {};

TEST_P(Chi2, SamplingMatchesPdf) {
  const Case& c = all_cases()[GetParam()];
  test::Chi2Result r =
      test::chi2_test([&](double ul, const Vec2& u, Vec3& wi) { return c.sample(c.wo, ul, u, wi); },
                      [&](const Vec3& wi) { return c.pdf(c.wo, wi); });
  double threshold = test::sidak(0.01, static_cast<int>(all_cases().size()));
  double produced = static_cast<double>(r.produced) / 1e6;
  std::printf(
      "[chi2] %-40s stat %10.1f dof %5d p %.4f (threshold %.2e) int(pdf) %.5f "
      "produced %.5f\n",
      c.name.c_str(), r.stat, r.dof, r.p_value, threshold, r.pdf_integral, produced);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_GT(r.p_value, threshold) << c.name;
  // The pdf integrates to the fraction of samples that produce a direction.
  EXPECT_LE(r.pdf_integral, 1.0 + 1e-3);
  EXPECT_NEAR(r.pdf_integral, produced, 5e-3) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Bsdfs, Chi2, ::testing::Range(0, static_cast<int>(all_cases().size())),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return all_cases()[info.param].name;
                         });

// The test can fail: sampling GGX at roughness 0.3 against the pdf of
// roughness 0.33 is rejected.
TEST(Chi2Power, RejectsAWrongPdf) {
  ConductorLobe sampled(0.3 * 0.3, Color(1.0)), other(0.33 * 0.33, Color(1.0));
  Vec3 wo = incident(40.0, false);
  test::Chi2Result r = test::chi2_test(
      [&](double, const Vec2& u, Vec3& wi) {
        BsdfSample s;
        if (!sampled.sample(wo, u, s)) return false;
        wi = s.wi;
        return true;
      },
      [&](const Vec3& wi) { return other.pdf(wo, wi); });
  std::printf("[chi2] wrong pdf: stat %.1f dof %d p %.3g\n", r.stat, r.dof, r.p_value);
  EXPECT_LT(r.p_value, test::sidak(0.01, static_cast<int>(all_cases().size())));
}

}  // namespace
}  // namespace lucent
