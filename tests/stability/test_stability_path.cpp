// Stability suite, the path tracer (issue 6, "where methods fail"); scenes
// built in C++ (not SDL: Lucent only), seeds fixed so that every figure is
// deterministic:
// - fireflies: a diffuse floor lit by a small, very bright emitter through a
//   rough metal sphere (a caustic path that next-event estimation cannot
//   reach), with and without clamp_indirect: the 99.9th percentile and the
//   largest pixel, the variance across seeds, and the bias that clamping
//   brings (mean against the unclamped mean);
// - energy conservation: the white furnace (a white sphere in a uniform
//   environment of 1) for diffuse, metal and glass, roughness 0..1: no pixel
//   may exceed 1 beyond noise, diffuse stays at 1, and single-scatter GGX's
//   known multiple-scattering loss is measured per roughness.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/stability/stability_support.h"

namespace lucent {
namespace {

int add_material(SceneDesc& d, const PbrMaterialDesc& p) {
  MaterialDesc m;
  m.pbr = std::make_shared<PbrMaterialDesc>(p);
  return d.add_material(m);
}

ObjectDesc sphere_at(const Vec3& c, double r, int material) {
  ObjectDesc o;
  o.shape = SphereDesc{c, r};
  o.material = material;
  return o;
}

RenderSettings path(int w, int h, int spp, uint64_t seed) {
  RenderSettings s;
  s.integrator = IntegratorKind::Path;
  s.width = w;
  s.height = h;
  s.spp = spp;
  s.threads = 2;
  s.seed = seed;
  return s;
}

// --- Fireflies ---------------------------------------------------------------

SceneDesc caustic_scene() {
  SceneDesc d;
  PbrMaterialDesc floor;
  floor.metallic = 0.0;
  floor.specular = 0.0;
  floor.base_color = Vec4(0.8, 0.8, 0.8, 1.0);
  floor.double_sided = true;
  ObjectDesc plane;
  plane.shape = PlaneDesc{Vec3(0, 1, 0), 0.0};
  plane.material = add_material(d, floor);
  d.objects.push_back(plane);
  PbrMaterialDesc metal;
  metal.metallic = 1.0;
  metal.roughness = 0.3;
  metal.base_color = Vec4(0.95, 0.95, 0.95, 1.0);
  d.objects.push_back(sphere_at(Vec3(0, 0.5, 0), 0.5, add_material(d, metal)));
  PbrMaterialDesc glow;
  glow.metallic = 0.0;
  glow.specular = 0.0;
  glow.base_color = Vec4(0, 0, 0, 1);
  glow.emissive = Color(1.0);
  glow.emissive_strength = 20000.0;
  // Above the frame: the camera never sees the emitter itself, only its
  // reflection in the metal (clamped: an indirect sample) and the caustic.
  d.objects.push_back(sphere_at(Vec3(0.8, 3.0, 0.5), 0.02, add_material(d, glow)));
  EnvironmentDesc env;
  env.color = Color(0.05);
  d.environment.push_back(env);
  d.camera.location = Vec3(0, 1.5, -3.5);
  d.camera.direction = glm::normalize(Vec3(0, -0.35, 1));
  d.camera.up = glm::normalize(glm::cross(d.camera.direction, Vec3(1.0, 0, 0))) * -1.0;
  return d;
}

struct Noise {
  double p999 = 0.0, max = 0.0, mean = 0.0, variance = 0.0;
};

// Over `seeds` renders: the 99.9th percentile and largest pixel luminance
// (all seeds pooled), the mean luminance, and the mean over pixels of the
// variance across seeds.
Noise fireflies(double clamp, int seeds, int spp) {
  const int w = 64, h = 48;
  SceneDesc d = caustic_scene();
  std::vector<std::vector<double>> lum;
  for (int k = 0; k < seeds; ++k) {
    RenderSettings s = path(w, h, spp, 1000 + uint64_t(k));
    s.path.clamp_indirect = clamp;
    Film f = render_scene(d, s);
    std::vector<double> l;
    for (const glm::vec4& p : f.pixels()) l.push_back(luminance(Color(p.r, p.g, p.b)));
    lum.push_back(l);
  }
  Noise n;
  std::vector<double> all;
  size_t pixels = lum[0].size();
  for (size_t i = 0; i < pixels; ++i) {
    double m = 0.0, m2 = 0.0;
    for (const auto& l : lum) {
      m += l[i];
      m2 += l[i] * l[i];
      all.push_back(l[i]);
    }
    m /= seeds;
    n.mean += m / double(pixels);
    n.variance += (m2 / seeds - m * m) * seeds / (seeds - 1.0) / double(pixels);
  }
  std::sort(all.begin(), all.end());
  n.p999 = all[size_t(0.999 * double(all.size() - 1))];
  n.max = all.back();
  return n;
}

TEST(StabilityPathTracer, FirefliesWithAndWithoutClampIndirect) {
  const int seeds = 4, spp = 16;
  const double clamp = 10.0;
  Noise raw = fireflies(0.0, seeds, spp);
  Noise clamped = fireflies(clamp, seeds, spp);
  double bias = clamped.mean / raw.mean - 1.0;
  std::printf("FIGURE fireflies: unclamped p99.9 %.3g max %.3g variance %.3g mean %.4g; clamp %g: p99.9 %.3g "
              "max %.3g variance %.3g mean %.4g (bias %.3g)\n",
              raw.p999, raw.max, raw.variance, raw.mean, clamp, clamped.p999, clamped.max, clamped.variance,
              clamped.mean, bias);
  // Each indirect sample adds at most `clamp`; the direct part of a floor
  // pixel is well under 2, so no clamped pixel can pass clamp + 2.
  EXPECT_LT(clamped.max, clamp + 2.0);
  // The caustic's fireflies: unclamped, the largest pixel is many times the
  // clamp; clamping cuts the variance across seeds at least tenfold.
  EXPECT_GT(raw.max, 5.0 * clamp);
  EXPECT_LT(clamped.variance, raw.variance / 10.0);
  // Clamping only removes energy (same seeds, same paths: every sample is
  // at most its unclamped value). How much is the caustic's share, which
  // the unclamped mean at this sample count estimates only roughly.
  EXPECT_LE(bias, 0.0);
  char note[300];
  std::snprintf(note, sizeof note,
                "%d seeds x %d spp, 64x48: unclamped p99.9 %.3g, max %.3g, variance %.3g; clamp_indirect %g: "
                "p99.9 %.3g, max %.3g, variance %.3g; bias of the mean %.1f%%",
                seeds, spp, raw.p999, raw.max, raw.variance, clamp, clamped.p999, clamped.max, clamped.variance,
                100.0 * bias);
  stability::record_figure({"path_fireflies_unclamped", "path tracer",
                            "Fireflies: caustic of a small bright emitter through a rough metal sphere, no clamp",
                            "largest pixel luminance", "luminance", raw.max, std::nullopt, 5.0 * clamp, 0.0,
                            "not SDL (Lucent only); the bound is a floor: the case must show fireflies. " +
                                std::string(note),
                            "min"});
  stability::record_figure({"path_fireflies_clamped", "path tracer",
                            "Fireflies with clamp_indirect 10", "largest pixel luminance", "luminance",
                            clamped.max, std::nullopt, clamp + 2.0, 0.0, "not SDL (Lucent only). " + std::string(note)});
}

// --- White furnace -----------------------------------------------------------

// The mean and largest |pixel - 1| over the pixels that see only the sphere,
// and the largest pixel value.
struct Furnace {
  double mean = 0.0, worst = 0.0, max = 0.0;
};

Furnace furnace(const PbrMaterialDesc& m) {
  SceneDesc d;
  d.objects.push_back(sphere_at(Vec3(0.0), 1.0, add_material(d, m)));
  EnvironmentDesc env;
  env.color = Color(1.0);
  d.environment.push_back(env);
  d.camera.location = Vec3(0, 0, -3);
  RenderSettings s = path(24, 24, 64, 7);
  s.path.max_bounces = s.path.max_diffuse = s.path.max_glossy = s.path.max_transmission = 64;
  Film f = render_scene(d, s);
  Furnace r;
  int n = 0;
  for (const glm::vec4& p : f.pixels()) {
    if (p.a < 0.999f) continue;
    double v = (p.r + p.g + p.b) / 3.0;
    r.mean += v;
    r.worst = std::max(r.worst, std::fabs(v - 1.0));
    r.max = std::max(r.max, v);
    ++n;
  }
  r.mean /= std::max(n, 1);
  return r;
}

TEST(StabilityPathTracer, WhiteFurnaceAcrossRoughness) {
  struct Kind {
    const char* name;
    double metallic, transmission, specular;
  };
  // Measured loss of single-scatter GGX at roughness 1 (see the note) is far
  // under these; more loss than this means energy went missing elsewhere.
  const Kind kinds[] = {{"diffuse", 0.0, 0.0, 0.0}, {"metal", 1.0, 0.0, 1.0}, {"glass", 0.0, 1.0, 1.0}};
  for (const Kind& k : kinds) {
    std::string losses;
    double worst_over = 0.0, worst_loss = 0.0, smooth_err = 0.0;
    for (double roughness : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      PbrMaterialDesc m;
      m.base_color = Vec4(1.0);
      m.metallic = k.metallic;
      m.transmission = k.transmission;
      m.specular = k.specular;
      m.roughness = roughness;
      m.double_sided = true;
      Furnace f = furnace(m);
      char b[64];
      std::snprintf(b, sizeof b, "%s%.2f: %.3f", losses.empty() ? "" : ", ", roughness, 1.0 - f.mean);
      losses += b;
      worst_over = std::max(worst_over, f.mean - 1.0);
      worst_loss = std::max(worst_loss, 1.0 - f.mean);
      if (roughness == 0.0) smooth_err = std::fabs(f.mean - 1.0);
      std::printf("FIGURE furnace_%s roughness %.2f: mean %.4f, max |pixel - 1| %.3f, max pixel %.3f\n", k.name,
                  roughness, f.mean, f.worst, f.max);
      // Energy never grows: the mean stays at or under 1 (64 spp noise ~0.005).
      EXPECT_LT(f.mean, 1.01) << k.name << " roughness " << roughness;
      if (std::string(k.name) == "diffuse") {
        EXPECT_LT(f.worst, 0.25) << "roughness " << roughness;
      }
    }
    // Smooth (roughness 0) non-absorbing materials conserve energy exactly.
    EXPECT_LT(smooth_err, 0.02) << k.name;
    // Single-scatter GGX loses energy at high roughness (Heitz et al. 2016,
    // "Multiple-scattering microfacet BSDFs": up to about 60% at alpha 1;
    // rough glass more, as light crosses the rough surface again and again
    // inside the sphere). Measured at roughness 1 over the sphere's pixels:
    // metal 0.614, glass 0.831 (reference/stability_known_differences.md);
    // the bounds leave the 64-spp noise and fail on any further loss.
    const double loss_bound = std::string(k.name) == "diffuse" ? 0.02 : std::string(k.name) == "metal" ? 0.63 : 0.85;
    EXPECT_LT(worst_loss, loss_bound) << k.name;
    stability::record_figure({std::string("path_furnace_") + k.name, "path tracer",
                              std::string("White furnace: white ") + k.name +
                                  " sphere in an environment of 1, roughness 0..1",
                              "largest energy loss 1 - mean (over roughness)", "fraction", worst_loss,
                              std::nullopt, loss_bound, 0.0,
                              "not SDL (Lucent only); loss per roughness " + losses +
                                  "; largest gain " + std::to_string(worst_over) +
                                  " (noise); single-scatter GGX's missing multiple scattering"});
  }
}

}  // namespace
}  // namespace lucent
