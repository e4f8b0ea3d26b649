// Rectangle and disk area lights (PhysicalLightDesc::Kind::Rectangle, Disk)
// in the path tracer, against closed forms of the irradiance they give a
// point on their axis, plus one-sidedness, camera visibility, validation and
// the Whitted stand-in.
//
// Closed forms (a receiver facing a light of uniform radiance L, on its axis
// at distance d; E = L * pi * F with F the view factor from a differential
// area to the light):
// - rectangle a x b: the sum of four corner rectangles (a/2) x (b/2), each
//   with the differential-element-to-parallel-rectangle view factor through
//   a corner (Howell, "A Catalog of Radiation Heat Transfer Configuration
//   Factors", case B-3; Modest, "Radiative Heat Transfer", App. D):
//   F = 1/(2 pi) [X/sqrt(1+X^2) atan(Y/sqrt(1+X^2)) + Y/sqrt(1+Y^2) atan(X/sqrt(1+Y^2))],
//   X = (a/2)/d, Y = (b/2)/d; so E = 2 L [ ... ] summed over the four.
//   (The "4 atan(a^2 / (4 d sqrt(a^2/2 + d^2)))" of a square is its solid
//   angle, not the cosine-weighted one the irradiance needs.)
// - disk of radius r: F = r^2 / (r^2 + d^2) (Howell B-4), E = pi L r^2 / (r^2 + d^2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/base/error.h"
#include "core/lights/area_light.h"
#include "core/render/renderer.h"

namespace lucent {
namespace {

std::shared_ptr<const PbrMaterialDesc> lambert(double albedo) {
  auto m = std::make_shared<PbrMaterialDesc>();
  m->base_color = Vec4(albedo, albedo, albedo, 1.0);
  m->metallic = 0.0;
  m->roughness = 1.0;
  m->specular = 0.0;  // a pure Lambertian
  m->double_sided = true;
  return m;
}

void add_floor(SceneDesc& d, double albedo) {
  MaterialDesc m;
  m.pbr = lambert(albedo);
  ObjectDesc plane;
  plane.shape = PlaneDesc{Vec3(0, 1, 0), 0.0};
  plane.material = d.add_material(m);
  d.objects.push_back(plane);
}

// An orthographic camera at height `height` looking down at a `size` square
// around the origin of the y = 0 plane.
void look_down(SceneDesc& d, double height, double size) {
  d.camera.kind = CameraDesc::Kind::Orthographic;
  d.camera.location = Vec3(0, height, 0);
  d.camera.direction = Vec3(0, -1, 0);
  d.camera.right = Vec3(size, 0, 0);
  d.camera.up = Vec3(0, 0, size);
}

PhysicalLightDesc area_light(PhysicalLightDesc::Kind kind, double height, Vec2 size, double radiance) {
  PhysicalLightDesc l;
  l.kind = kind;
  l.name = "area";
  l.position = Vec3(0, height, 0);
  l.direction = Vec3(0, -1, 0);
  l.axis_u = Vec3(1, 0, 0);
  l.size = size;
  l.intensity = Color(radiance);
  return l;
}

RenderSettings path_settings(int n, int spp) {
  RenderSettings s;
  s.integrator = IntegratorKind::Path;
  s.width = s.height = n;
  s.spp = spp;
  s.threads = 2;
  s.path.max_bounces = 1;  // the floor's direct light only
  return s;
}

double mean_green(const Film& f) {
  double sum = 0.0;
  for (const glm::vec4& p : f.pixels()) sum += p.g;
  return sum / double(f.pixels().size());
}

double corner_term(double x, double y) {
  return x / std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) +
         y / std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y));
}

double rectangle_irradiance(double radiance, double a, double b, double d) {
  return 2.0 * radiance * corner_term(a / 2 / d, b / 2 / d);
}

double disk_irradiance(double radiance, double r, double d) { return kPi * radiance * r * r / (r * r + d * d); }

// The floor's radiance on the light's axis: rho / pi * E (a 1 mm patch).
double render_axis_radiance(const PhysicalLightDesc& light, double albedo, int spp) {
  SceneDesc d;
  add_floor(d, albedo);
  d.physical_lights.push_back(light);
  look_down(d, 10.0, 1e-3);
  return mean_green(render_scene(d, path_settings(8, spp)));
}

TEST(AreaLightFormulas, CornerTermLimits) {
  // Close in, a rectangle fills the hemisphere (E = pi L); far, it is a
  // point of intensity L * a * b (E = L a b / d^2).
  EXPECT_NEAR(rectangle_irradiance(1.0, 1e4, 1e4, 1.0), kPi, 1e-3);
  EXPECT_NEAR(rectangle_irradiance(1.0, 0.02, 0.03, 10.0), 0.02 * 0.03 / 100.0, 1e-9);
}

TEST(AreaLightSampling, HitAnswersTheSamplePdf) {
  // MIS needs hit() to give the pdf sample() had for the same direction:
  // near (spherical-rectangle sampling), far (area sampling) and for disks.
  for (auto kind : {PhysicalLightDesc::Kind::Rectangle, PhysicalLightDesc::Kind::Disk}) {
    PhysicalLightDesc d = area_light(kind, 1.0, Vec2(2.0, 1.0), 1.0);
    d.axis_u = glm::normalize(Vec3(1, 0, 1));
    AreaLight light(d);
    for (Vec3 p : {Vec3(0.1, 0.8, 0.0), Vec3(0.3, 0.0, -0.2), Vec3(3.0, -2.0, 1.0), Vec3(40.0, -60.0, 5.0)})
      for (int i = 0; i < 16; ++i) {
        Vec2 u((i % 4 + 0.37) / 4.0, (i / 4 + 0.61) / 4.0);
        Vec3 wi;
        double dist, pdf, t, hit_pdf;
        Color le;
        ASSERT_TRUE(light.sample(p, u, wi, dist, le, pdf));
        ASSERT_TRUE(light.hit(Ray{p, wi}, kInfinity, t, le, hit_pdf));
        EXPECT_NEAR(t, dist, 1e-9 * (1.0 + dist));
        EXPECT_NEAR(hit_pdf / pdf, 1.0, 1e-9);
      }
  }
}

TEST(AreaLightSampling, EstimatorMatchesClosedFormClose) {
  // Averaging L cos / pdf over a stratified grid of samples gives the
  // irradiance, here close to a large rectangle (nearly the whole
  // hemisphere), where the spherical-rectangle sampling is used.
  const double dist = 0.05;
  PhysicalLightDesc d = area_light(PhysicalLightDesc::Kind::Rectangle, dist, Vec2(2.0, 1.0), 1.0);
  AreaLight light(d);
  const int n = 128;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Vec3 wi;
      double dd, pdf;
      Color le;
      ASSERT_TRUE(light.sample(Vec3(0.0), Vec2((i + 0.5) / n, (j + 0.5) / n), wi, dd, le, pdf));
      sum += le.g * wi.y / pdf;
    }
  double expected = rectangle_irradiance(1.0, 2.0, 1.0, dist);
  std::printf("spherical rectangle, d = 0.05, 128^2 samples: %.6f vs closed form %.6f\n", sum / (n * n),
              expected);
  EXPECT_NEAR(sum / (n * n) / expected, 1.0, 1e-3) << sum / (n * n) << " vs " << expected;
}

TEST(PathAreaLight, RectangleOnAxisIrradiance) {
  const double L = 3.0, rho = 0.5;
  for (double dist : {0.5, 1.0, 3.0}) {
    PhysicalLightDesc l = area_light(PhysicalLightDesc::Kind::Rectangle, dist, Vec2(2.0, 1.0), L);
    double expected = rho / kPi * rectangle_irradiance(L, 2.0, 1.0, dist);
    double got = render_axis_radiance(l, rho, 256);
    std::printf("rectangle 2 x 1 at d = %g: %.5f vs closed form %.5f (ratio %.4f)\n", dist, got,
                expected, got / expected);
    EXPECT_NEAR(got / expected, 1.0, 0.01) << "d = " << dist << ": " << got << " vs " << expected;
  }
}

// E at (px, 0, pz) from a downward rectangle [x0, x1] x [z0, z1] at height
// h: the integral of L cos cos / r^2 over it, by the midpoint rule.
double quadrature_irradiance(double radiance, double x0, double x1, double z0, double z1, double h,
                             double px, double pz) {
  const int n = 400;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double x = x0 + (i + 0.5) * (x1 - x0) / n - px, z = z0 + (j + 0.5) * (z1 - z0) / n - pz;
      double r2 = x * x + z * z + h * h;
      sum += h * h / (r2 * r2);
    }
  return radiance * sum * (x1 - x0) * (z1 - z0) / (double(n) * n);
}

TEST(PathAreaLight, RectangleAxesFollowAxisU) {
  // A 2 x 0.5 light seen from (1.5, 0, 0), off its axis: size.x runs along
  // axis_u, size.y along direction x axis_u (here (0,-1,0) x (0,0,1) = -x).
  const double L = 2.0;
  PhysicalLightDesc l = area_light(PhysicalLightDesc::Kind::Rectangle, 1.0, Vec2(2.0, 0.5), L);
  SceneDesc d;
  add_floor(d, 1.0);
  d.physical_lights.push_back(l);
  look_down(d, 10.0, 1e-3);
  d.camera.location = Vec3(1.5, 10.0, 0.0);
  double along = mean_green(render_scene(d, path_settings(8, 256)));
  d.physical_lights[0].axis_u = Vec3(0, 0, 1);
  double across = mean_green(render_scene(d, path_settings(8, 256)));
  double want_along = quadrature_irradiance(L, -1.0, 1.0, -0.25, 0.25, 1.0, 1.5, 0.0) / kPi;
  double want_across = quadrature_irradiance(L, -0.25, 0.25, -1.0, 1.0, 1.0, 1.5, 0.0) / kPi;
  EXPECT_NEAR(along / want_along, 1.0, 0.01) << along << " vs " << want_along;
  EXPECT_NEAR(across / want_across, 1.0, 0.01) << across << " vs " << want_across;
}

TEST(PathAreaLight, DiskOnAxisIrradiance) {
  const double L = 4.0, rho = 0.8, r = 0.75;
  for (double dist : {0.3, 1.0, 2.5}) {
    PhysicalLightDesc l = area_light(PhysicalLightDesc::Kind::Disk, dist, Vec2(2 * r, 2 * r), L);
    double expected = rho / kPi * disk_irradiance(L, r, dist);
    double got = render_axis_radiance(l, rho, 256);
    std::printf("disk r = 0.75 at d = %g: %.5f vs closed form %.5f (ratio %.4f)\n", dist, got,
                expected, got / expected);
    EXPECT_NEAR(got / expected, 1.0, 0.01) << "d = " << dist << ": " << got << " vs " << expected;
  }
}

TEST(PathAreaLight, OneSided) {
  // A camera looking at the floor's origin from low on the side (its ray
  // passes under the light), lit by a light 1 above: turned to face up, the
  // light sends the floor nothing.
  for (auto kind : {PhysicalLightDesc::Kind::Rectangle, PhysicalLightDesc::Kind::Disk}) {
    SceneDesc d;
    add_floor(d, 1.0);
    d.physical_lights.push_back(area_light(kind, 1.0, Vec2(1.0, 1.0), 5.0));
    look_down(d, 0.5, 1e-3);
    d.camera.location = Vec3(5.0, 0.5, 0.0);
    d.camera.direction = Vec3(-5.0, -0.5, 0.0);
    d.camera.right = Vec3(0, 0, 1e-3);
    d.camera.up = Vec3(0.1e-3, -1e-3, 0);
    RenderSettings s = path_settings(4, 64);
    EXPECT_GT(mean_green(render_scene(d, s)), 0.5);
    d.physical_lights[0].direction = Vec3(0, 1, 0);
    EXPECT_EQ(mean_green(render_scene(d, s)), 0.0);
  }
}

TEST(PathAreaLight, SeenByCameraFromTheFrontOnly) {
  // Cycles 3.4 shows area lights to camera rays (object visible_camera is on
  // by default): the camera below a downward light sees its radiance, the
  // camera above sees through its back.
  SceneDesc d;
  d.physical_lights.push_back(area_light(PhysicalLightDesc::Kind::Disk, 1.0, Vec2(1.0, 1.0), 7.0));
  look_down(d, 3.0, 0.5);
  RenderSettings s = path_settings(4, 4);
  EXPECT_EQ(mean_green(render_scene(d, s)), 0.0);
  d.camera.location = Vec3(0, -3, 0);
  d.camera.direction = Vec3(0, 1, 0);
  Film f = render_scene(d, s);
  for (const glm::vec4& p : f.pixels()) EXPECT_NEAR(p.g, 7.0, 1e-5);
}

TEST(PathAreaLight, InvalidLightsAreErrors) {
  auto fails = [](PhysicalLightDesc l) {
    SceneDesc d;
    add_floor(d, 0.5);
    d.physical_lights.push_back(l);
    look_down(d, 10.0, 1.0);
    EXPECT_THROW(render_scene(d, path_settings(2, 1)), Error);
  };
  PhysicalLightDesc good = area_light(PhysicalLightDesc::Kind::Rectangle, 1.0, Vec2(1.0, 1.0), 1.0);
  PhysicalLightDesc l = good;
  l.size = Vec2(0.0, 1.0);
  fails(l);
  l = good;
  l.kind = PhysicalLightDesc::Kind::Disk;
  l.size = Vec2(1.0, -1.0);
  fails(l);
  l = good;
  l.axis_u = Vec3(1, 1, 0);  // not perpendicular to the direction (0, -1, 0)
  fails(l);
  l = good;
  l.axis_u = Vec3(0.0);
  fails(l);
  l = good;
  l.intensity = Color(1.0, -0.5, 1.0);
  fails(l);
  l = good;
  l.size = Vec2(std::nan(""), 1.0);
  fails(l);
}

TEST(PathAreaLight, PowerWeighsLightChoice) {
  // A dim disk beside a bright rectangle: light choice by power (pi L A)
  // must still give each its closed-form share at its own axis point.
  const double rho = 0.5;
  SceneDesc d;
  add_floor(d, rho);
  PhysicalLightDesc rect = area_light(PhysicalLightDesc::Kind::Rectangle, 1.0, Vec2(1.0, 1.0), 20.0);
  PhysicalLightDesc disk = area_light(PhysicalLightDesc::Kind::Disk, 1.0, Vec2(1.0, 1.0), 0.5);
  disk.position = Vec3(50.0, 1.0, 0.0);  // far enough for the other's light to be tiny
  d.physical_lights = {rect, disk};
  look_down(d, 10.0, 1e-3);
  d.camera.location = Vec3(50.0, 10.0, 0.0);
  double got = mean_green(render_scene(d, path_settings(8, 512)));
  // Seen from there the rectangle is a far source of intensity L A cos:
  // E = L A cos_l cos_r / r^2 with both cosines 1 / r.
  const double r2 = 50.0 * 50.0 + 1.0;
  double from_rect = rho / kPi * 20.0 * 1.0 / (r2 * r2);
  double expected = rho / kPi * disk_irradiance(0.5, 0.5, 1.0) + from_rect;
  EXPECT_NEAR(got / expected, 1.0, 0.02) << got << " vs " << expected;
}

TEST(WhittedAreaLight, StandInLightsTheFrontOnly) {
  // The Whitted stand-in (a cos-weighted spot over a 5 x 5 grid, colour
  // L A / (2 pi), fade 2 / (1 + d^2)): the floor's light beneath a
  // downward light, nothing beneath an upward one, and within the
  // documented approximation of the physical value a few units away.
  const double L = 3.0, rho = 0.5, dist = 4.0;
  SceneDesc d;
  add_floor(d, rho);
  d.physical_lights.push_back(area_light(PhysicalLightDesc::Kind::Rectangle, dist, Vec2(0.5, 0.5), L));
  look_down(d, 10.0, 1e-3);
  RenderSettings s = path_settings(4, 1);
  s.integrator = IntegratorKind::Whitted;
  double front = mean_green(render_scene(d, s));
  double physical = rho / kPi * rectangle_irradiance(L, 0.5, 0.5, dist);
  std::printf("Whitted stand-in at d = 4: %.6f vs physical %.6f (ratio %.3f)\n", front, physical,
              front / physical);
  EXPECT_GT(front, 0.0);
  EXPECT_NEAR(front / physical, 1.0, 0.25) << front << " vs " << physical;
  d.physical_lights[0].direction = Vec3(0, 1, 0);
  EXPECT_EQ(mean_green(render_scene(d, s)), 0.0);
}

}  // namespace
}  // namespace lucent
