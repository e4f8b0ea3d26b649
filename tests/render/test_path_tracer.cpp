// Analytic tests of the path tracer: scenes whose radiance is known in
// closed form (a white furnace, a diffuse sphere lit from its centre, the
// Lambertian irradiance of a point light on a plane), plus determinism,
// progressive passes and cancellation.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "core/render/integrator_choice.h"
#include "core/render/renderer.h"

namespace lucent {
namespace {

std::shared_ptr<const PbrMaterialDesc> lambert(double albedo) {
  auto m = std::make_shared<PbrMaterialDesc>();
  m->base_color = Vec4(albedo, albedo, albedo, 1.0);
  m->metallic = 0.0;
  m->roughness = 1.0;
  m->specular = 0.0;  // no specular layer: a pure Lambertian
  m->double_sided = true;
  return m;
}

int add_pbr(SceneDesc& d, std::shared_ptr<const PbrMaterialDesc> p) {
  MaterialDesc m;
  m.pbr = std::move(p);
  return d.add_material(m);
}

ObjectDesc sphere(double radius, int material) {
  ObjectDesc o;
  o.shape = SphereDesc{Vec3(0.0), radius};
  o.material = material;
  return o;
}

// An orthographic camera at height `height` looking straight down at a
// `size` x `size` square of the y = 0 plane (film x along +x, up along +z).
void look_down(SceneDesc& d, double height, double size) {
  d.camera.kind = CameraDesc::Kind::Orthographic;
  d.camera.location = Vec3(0, height, 0);
  d.camera.direction = Vec3(0, -1, 0);
  d.camera.right = Vec3(size, 0, 0);
  d.camera.up = Vec3(0, 0, size);
}

// The plane y = 0, Lambertian with `albedo`.
void add_floor(SceneDesc& d, double albedo) {
  ObjectDesc plane;
  plane.shape = PlaneDesc{Vec3(0, 1, 0), 0.0};
  plane.material = add_pbr(d, lambert(albedo));
  d.objects.push_back(plane);
}

// A square of half-size `half` in the plane y = `y`, centred on the y axis.
MeshDesc square(double y, double half) {
  MeshDesc m;
  m.positions = {{-half, y, -half}, {half, y, -half}, {half, y, half}, {-half, y, half}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// A black emitter of radiance `strength` (a glTF emissive material).
int add_glow(SceneDesc& d, double strength) {
  auto glow = std::make_shared<PbrMaterialDesc>(*lambert(0.0));
  glow->emissive = Color(1.0);
  glow->emissive_strength = strength;
  return add_pbr(d, glow);
}

// Places each of d.meshes once, mesh i with materials[i].
void place_meshes(SceneDesc& d, const std::vector<int>& materials) {
  for (size_t i = 0; i < d.meshes.size(); ++i) {
    ObjectDesc o;
    o.shape = MeshRefDesc{int(i)};
    o.material = materials[i];
    d.objects.push_back(o);
  }
}

RenderSettings path_settings(int w, int h, int spp) {
  RenderSettings s;
  s.integrator = IntegratorKind::Path;
  s.width = w;
  s.height = h;
  s.spp = spp;
  s.threads = 2;
  return s;
}

double mean_channel(const Film& f, int c) {
  double sum = 0.0;
  for (const glm::vec4& p : f.pixels()) sum += p[c];
  return sum / double(f.pixels().size());
}

// A white (albedo 1) diffuse sphere in a uniform environment of radiance 1
// reflects exactly what falls on it: radiance 1 everywhere.
TEST(PathTracer, WhiteFurnace) {
  SceneDesc d;
  d.objects.push_back(sphere(1.0, add_pbr(d, lambert(1.0))));
  EnvironmentDesc env;
  env.color = Color(1.0);
  d.environment.push_back(env);
  d.camera.location = Vec3(0, 0, -3);
  RenderSettings s = path_settings(32, 24, 64);
  s.path.max_bounces = s.path.max_diffuse = 64;
  Film f = render_scene(d, s);
  double worst = 0.0;
  for (const glm::vec4& p : f.pixels()) worst = std::max(worst, std::fabs(double(p.r) - 1.0));
  EXPECT_NEAR(mean_channel(f, 0), 1.0, 0.01);
  // Russian roulette and the truncated series add noise, not bias.
  EXPECT_LT(worst, 0.25);
}

// pbrt-v4's test: inside a closed sphere of albedo 0.5 with a point light of
// intensity pi at the centre, the direct radiance 0.5/pi * pi/r^2 = 0.5 plus
// the interreflections 0.5^k sum to 1.
TEST(PathTracer, DiffuseSphereLitFromInside) {
  SceneDesc d;
  d.objects.push_back(sphere(1.0, add_pbr(d, lambert(0.5))));
  PhysicalLightDesc l;
  l.position = Vec3(0.0);
  l.intensity = Color(kPi);
  d.physical_lights.push_back(l);
  d.camera.location = Vec3(0.0, 0.0, 0.0);
  RenderSettings s = path_settings(24, 18, 64);
  s.path.max_bounces = s.path.max_diffuse = 100;
  Film f = render_scene(d, s);
  EXPECT_NEAR(mean_channel(f, 0), 1.0, 0.01);
  EXPECT_NEAR(mean_channel(f, 2), 1.0, 0.01);
}

// A point light of intensity I at height h over a Lambertian plane of albedo
// rho: L(x) = rho / pi * I * h / d^3, seen by an orthographic camera from above.
TEST(PathTracer, LambertianIrradianceFromPointLight) {
  SceneDesc d;
  add_floor(d, 0.8);
  PhysicalLightDesc l;
  const double h = 1.5, I = 10.0;
  l.position = Vec3(0.0, h, 0.0);
  l.intensity = Color(I);
  d.physical_lights.push_back(l);
  look_down(d, 5.0, 4.0);
  const int n = 40;
  RenderSettings s = path_settings(n, n, 16);
  Film f = render_scene(d, s);
  double worst = 0.0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      // Pixel centre on the plane; the film position maps to right/up.
      double px = ((x + 0.5) / n - 0.5) * 4.0, pz = (0.5 - (y + 0.5) / n) * 4.0;
      double dist = std::sqrt(px * px + pz * pz + h * h);
      double expected = 0.8 / kPi * I * h / (dist * dist * dist);
      worst = std::max(worst, std::fabs(f.get(x, y).g - expected) / expected);
    }
  // The only error is the pixel footprint (the samples spread over the pixel).
  EXPECT_LT(worst, 0.02);
}

// A uniformly bright sphere wholly above the horizon gives a Lambertian
// plane exactly the irradiance of a point light of the same intensity at its
// centre; light sampling and BSDF rays that hit the sphere (MIS) must add up
// to it.
TEST(PathTracer, SphereLightIrradianceEqualsPointLight) {
  SceneDesc d;
  add_floor(d, 0.8);
  PhysicalLightDesc l;
  const double h = 1.0, I = 10.0;
  l.position = Vec3(0.0, h, 0.0);
  l.intensity = Color(I);
  l.radius = 0.5;
  d.physical_lights.push_back(l);
  look_down(d, 5.0, 4.0);
  const int n = 24;
  RenderSettings s = path_settings(n, n, 256);
  s.path.max_bounces = 1;
  Film f = render_scene(d, s);
  double sum_err = 0.0, worst = 0.0;
  int count = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      double px = ((x + 0.5) / n - 0.5) * 4.0, pz = (0.5 - (y + 0.5) / n) * 4.0;
      double dist = std::sqrt(px * px + pz * pz + h * h);
      if (h / dist < 0.5 + 0.05) continue;  // the sphere dips below the horizon there
      double expected = 0.8 / kPi * I * h / (dist * dist * dist);
      // The sphere itself is seen from above in the middle pixels: skip those.
      if (px * px + pz * pz < 0.6 * 0.6) continue;
      double err = (f.get(x, y).g - expected) / expected;
      sum_err += err;
      worst = std::max(worst, std::fabs(err));
      ++count;
    }
  ASSERT_GT(count, 50);
  EXPECT_LT(std::fabs(sum_err / count), 0.01) << "mean relative error (bias)";
  EXPECT_LT(worst, 0.05);
}

// An emissive square (a glTF emissive mesh) over a Lambertian floor: the
// radiance below its centre is rho / pi times the irradiance, integrated
// here by quadrature over the square. Near the origin, where ray offsets are
// largest relative to distances, this once found every emitter shadowing
// itself.
TEST(PathTracer, EmissiveQuadIrradianceByQuadrature) {
  SceneDesc d;
  const double a = 0.5, h = 1.0;
  d.meshes = {square(0.0, 10.0), square(h, a)};
  place_meshes(d, {add_pbr(d, lambert(0.8)), add_glow(d, 5.0)});
  look_down(d, 0.5, 0.01);
  double irradiance = 0.0;
  const int n = 400;
  const double cell = 2.0 * a / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double x = -a + (i + 0.5) * cell, z = -a + (j + 0.5) * cell;
      double d2 = x * x + z * z + h * h;
      irradiance += 5.0 * (h * h / d2) / d2 * cell * cell;  // L cos cos' dA / r^2
    }
  RenderSettings s = path_settings(4, 4, 4096);
  s.path.max_bounces = 1;
  Film f = render_scene(d, s);
  EXPECT_NEAR(mean_channel(f, 1), 0.8 / kPi * irradiance, 0.01 * 0.8 / kPi * irradiance);
}

// The same at grazing angles: a ceiling point 2 cm above a double-sided
// lamp and beside it sees the lamp's back face edge-on (the Cornell box's
// ceiling). Shadow rays from the offset origin must still reach the sampled
// point; kept parallel to the light direction they hit the lamp's plane early.
TEST(PathTracer, GrazingEmitterLightsTheCeilingBesideIt) {
  SceneDesc d;
  const double a = 0.25, hc = 2.0, hl = 1.98, px = 0.3;
  d.meshes = {square(hc, 1.0), square(hl, a)};
  place_meshes(d, {add_pbr(d, lambert(0.8)), add_glow(d, 5.0)});
  d.camera.kind = CameraDesc::Kind::Orthographic;  // looking up at (px, hc, 0)
  d.camera.location = Vec3(px, 1.0, 0);
  d.camera.direction = Vec3(0, 1, 0);
  d.camera.right = Vec3(0.001, 0, 0);
  d.camera.up = Vec3(0, 0, 0.001);
  double irradiance = 0.0;
  const int n = 800;
  const double cell = 2.0 * a / n, h = hc - hl;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double x = -a + (i + 0.5) * cell - px, z = -a + (j + 0.5) * cell;
      double d2 = x * x + z * z + h * h;
      irradiance += 5.0 * (h * h / d2) / d2 * cell * cell;
    }
  RenderSettings s = path_settings(2, 2, 8192);
  s.path.max_bounces = 1;
  Film f = render_scene(d, s);
  double expected = 0.8 / kPi * irradiance;
  EXPECT_NEAR(mean_channel(f, 1), expected, 0.03 * expected);
}

TEST(PathTracer, RepeatsAndProgressiveEqualsOnePass) {
  SceneDesc d;
  d.objects.push_back(sphere(1.0, add_pbr(d, lambert(0.7))));
  EnvironmentDesc env;
  env.color = Color(0.5, 0.7, 1.0);
  d.environment.push_back(env);
  d.camera.location = Vec3(0, 0, -3);
  RenderSettings one = path_settings(24, 16, 8);
  Film a = render_scene(d, one);
  one.threads = 1;
  Film b = render_scene(d, one);
  RenderSettings prog = path_settings(24, 16, 8);
  prog.progressive = true;
  std::vector<int> passes;
  prog.on_pass = [&](const Film&, int done) { passes.push_back(done); };
  Film c = render_scene(d, prog);
  EXPECT_EQ(passes, (std::vector<int>{1, 2, 4, 8}));
  for (size_t i = 0; i < a.pixels().size(); ++i) {
    ASSERT_EQ(a.pixels()[i], b.pixels()[i]) << "pixel " << i << " differs between thread counts";
    ASSERT_NEAR(a.pixels()[i].r, c.pixels()[i].r, 1e-5) << "pixel " << i;
  }
}

TEST(PathTracer, CancelStopsSoon) {
  SceneDesc d;
  d.objects.push_back(sphere(1.0, add_pbr(d, lambert(0.9))));
  EnvironmentDesc env;
  d.environment.push_back(env);
  d.camera.location = Vec3(0, 0, -3);
  RenderSettings s = path_settings(320, 240, 1 << 20);
  s.progressive = true;
  std::atomic<bool> cancel{false};
  s.cancel = &cancel;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancel = true;
  });
  auto t0 = std::chrono::steady_clock::now();
  RenderStats st;
  render_scene(d, s, &st);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stopper.join();
  EXPECT_TRUE(st.cancelled);
  EXPECT_LT(st.path_spp, 1 << 20);
  EXPECT_LT(seconds, 0.3 + 1.0);  // the tile in flight finishes, nothing more
}

TEST(IntegratorChoice, AutoPicksWhittedForPovAndPathForPbr) {
  SceneDesc pov;
  pov.objects.push_back(sphere(1.0, -1));
  LightDesc l;
  pov.lights.push_back(l);
  IntegratorChoice c = choose_integrator(pov, IntegratorKind::Auto);
  EXPECT_EQ(c.kind, IntegratorKind::Whitted);

  SceneDesc pbr;
  pbr.objects.push_back(sphere(1.0, add_pbr(pbr, lambert(0.5))));
  c = choose_integrator(pbr, IntegratorKind::Auto);
  EXPECT_EQ(c.kind, IntegratorKind::Path);
  ASSERT_FALSE(c.features.empty());
  EXPECT_NE(c.features[0].find("diffuse interreflection"), std::string::npos) << c.features[0];
  EXPECT_EQ(choose_integrator(pbr, IntegratorKind::Whitted).kind, IntegratorKind::Whitted);
}

}  // namespace
}  // namespace lucent
