// The C ABI's camera features (CameraDesc shift, clipping, thin-lens depth of
// field) and the auxiliary passes (AovBuffers: depth, normal, albedo), in the
// path tracer and the Whitted integrator, on scenes whose images are known:
// glowing squares on black, and a plane at a known distance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/base/error.h"
#include "core/render/renderer.h"

namespace lucent {
namespace {

RenderSettings settings(IntegratorKind kind, int w, int h, int spp) {
  RenderSettings s;
  s.integrator = kind;
  s.width = w;
  s.height = h;
  s.spp = spp;
  s.threads = 2;
  return s;
}

// A material that shows `color` by itself: emissive glTF (path tracer) or
// POV-Ray ambient 1, diffuse 0 (Whitted, under ambient_light 1).
int glow(SceneDesc& d, Color color, bool pov) {
  MaterialDesc m;
  if (pov) {
    m.pigment = PigmentDesc::solid(color);
    m.finish.ambient = Color(1.0);
    m.finish.diffuse = 0.0;
  } else {
    auto p = std::make_shared<PbrMaterialDesc>();
    p->base_color = Vec4(0.0, 0.0, 0.0, 1.0);
    p->metallic = 0.0;
    p->specular = 0.0;
    p->emissive = color;
    p->double_sided = true;
    m.pbr = p;
  }
  return d.add_material(m);
}

// A square of side `side` facing -z at (cx, cy, z).
void add_square(SceneDesc& d, double cx, double cy, double z, double side, int material) {
  MeshDesc m;
  double h = side / 2;
  m.positions = {{cx - h, cy - h, z}, {cx + h, cy - h, z}, {cx + h, cy + h, z}, {cx - h, cy + h, z}};
  m.indices = {0, 2, 1, 0, 3, 2};
  d.meshes.push_back(m);
  ObjectDesc o;
  o.shape = MeshRefDesc{int(d.meshes.size()) - 1};
  o.material = material;
  d.objects.push_back(o);
}

// Perspective camera at the origin looking +z with a 90 degree square view.
void look_forward(SceneDesc& d) {
  d.camera.kind = CameraDesc::Kind::Perspective;
  d.camera.location = Vec3(0.0);
  d.camera.direction = Vec3(0, 0, 1);
  d.camera.right = Vec3(2, 0, 0);
  d.camera.up = Vec3(0, 2, 0);
}

struct Blob {
  double energy = 0.0, cx = 0.0, cy = 0.0, rms = 0.0;
};

// The brightness-weighted centroid and RMS radius of channel c over the
// pixels with x in [x0, x1).
Blob measure(const Film& f, int c, int x0, int x1) {
  Blob b;
  for (int y = 0; y < f.height(); ++y)
    for (int x = x0; x < x1; ++x) {
      double v = f.get(x, y)[c];
      b.energy += v;
      b.cx += v * (x + 0.5);
      b.cy += v * (y + 0.5);
    }
  if (b.energy <= 0.0) return b;
  b.cx /= b.energy;
  b.cy /= b.energy;
  for (int y = 0; y < f.height(); ++y)
    for (int x = x0; x < x1; ++x) {
      double v = f.get(x, y)[c], dx = x + 0.5 - b.cx, dy = y + 0.5 - b.cy;
      b.rms += v * (dx * dx + dy * dy);
    }
  b.rms = std::sqrt(b.rms / b.energy);
  return b;
}

class CameraBoth : public ::testing::TestWithParam<IntegratorKind> {
 protected:
  bool pov() const { return GetParam() == IntegratorKind::Whitted; }
};

TEST_P(CameraBoth, ShiftMovesThePictureByTheStatedPixels) {
  // x0 += shift.x moves the picture shift.x * W to the left; y0 += shift.y
  // moves it shift.y * H down (rows grow downward).
  SceneDesc d;
  look_forward(d);
  add_square(d, 0.0, 0.0, 4.0, 0.8, glow(d, Color(1.0), pov()));
  const int w = 120, h = 80;
  RenderSettings s = settings(GetParam(), w, h, 64);
  Blob base = measure(render_scene(d, s), 1, 0, w);
  d.camera.shift = Vec2(0.125, -0.25);
  Blob moved = measure(render_scene(d, s), 1, 0, w);
  ASSERT_GT(base.energy, 0.0);
  // 15 and 20 pixels; Whitted samples pixel centres (exact), the path
  // tracer jittered points (edge noise of a few hundredths of a pixel).
  EXPECT_NEAR(moved.cx - base.cx, -0.125 * w, 0.1);  // 15 to the left
  EXPECT_NEAR(moved.cy - base.cy, -0.25 * h, 0.1);   // 20 down by -20: up
  EXPECT_NEAR(moved.energy / base.energy, 1.0, 0.01);
}

TEST_P(CameraBoth, ClipStartRemovesANearOccluderAndClipEndAFarSurface) {
  // Red square 1 ahead hides a green one 5 ahead; clip_start 2 shows the
  // green; clip_end 3 (start 0) keeps the red; clip window [2, 3] shows
  // neither (black).
  SceneDesc d;
  look_forward(d);
  add_square(d, 0.0, 0.0, 1.0, 4.0, glow(d, Color(1, 0, 0), pov()));
  add_square(d, 0.0, 0.0, 5.0, 40.0, glow(d, Color(0, 1, 0), pov()));
  RenderSettings s = settings(GetParam(), 16, 16, 2);
  auto centre = [&] { return render_scene(d, s).get(8, 8); };
  glm::vec4 c = centre();
  EXPECT_NEAR(c.r, 1.0, 1e-4);
  EXPECT_NEAR(c.g, 0.0, 1e-4);
  d.camera.clip_start = 2.0;
  c = centre();
  EXPECT_NEAR(c.r, 0.0, 1e-4);
  EXPECT_NEAR(c.g, 1.0, 1e-4);
  d.camera.clip_start = 0.0;
  d.camera.clip_end = 3.0;
  c = centre();
  EXPECT_NEAR(c.r, 1.0, 1e-4);
  d.camera.clip_start = 2.0;
  c = centre();
  EXPECT_NEAR(c.r + c.g, 0.0, 1e-4);
}

TEST_P(CameraBoth, ClippingIsByPlanesAcrossTheForwardAxisAsInBlender) {
  // A wall 3 ahead fills the 90 degree view; at the image corner its points
  // are 3 / cos(54.7 deg) = 5.2 along the ray. A clip_end plane at 3.05
  // keeps the whole wall (clipping along the ray would cut the corners), and
  // a clip_start plane at 2.95 keeps it too while one at 3.05 removes it all.
  SceneDesc d;
  look_forward(d);
  add_square(d, 0.0, 0.0, 3.0, 40.0, glow(d, Color(1, 0, 0), pov()));
  RenderSettings s = settings(GetParam(), 16, 16, 1);
  d.camera.clip_end = 3.05;
  Film f = render_scene(d, s);
  EXPECT_NEAR(f.get(0, 0).r, 1.0, 1e-4);
  EXPECT_NEAR(f.get(15, 15).r, 1.0, 1e-4);
  d.camera.clip_end = kInfinity;
  d.camera.clip_start = 2.95;
  EXPECT_NEAR(render_scene(d, s).get(0, 0).r, 1.0, 1e-4);
  d.camera.clip_start = 3.05;
  f = render_scene(d, s);
  EXPECT_NEAR(f.get(0, 0).r + f.get(8, 8).r, 0.0, 1e-4);
}

TEST_P(CameraBoth, BadCameraValuesAreErrors) {
  SceneDesc d;
  look_forward(d);
  add_square(d, 0.0, 0.0, 4.0, 1.0, glow(d, Color(1.0), pov()));
  RenderSettings s = settings(GetParam(), 8, 8, 1);
  d.camera.clip_start = 5.0;
  d.camera.clip_end = 1.0;
  EXPECT_THROW(render_scene(d, s), Error);
  d.camera.clip_start = -1.0;
  d.camera.clip_end = kInfinity;
  EXPECT_THROW(render_scene(d, s), Error);
  d.camera.clip_start = 0.0;
  d.camera.aperture_radius = 0.1;
  d.camera.focus_distance = 0.0;
  EXPECT_THROW(render_scene(d, s), Error);
  d.camera.focus_distance = 1.0;
  d.camera.shift = Vec2(std::nan(""), 0.0);
  EXPECT_THROW(render_scene(d, s), Error);
}

INSTANTIATE_TEST_SUITE_P(Integrators, CameraBoth,
                         ::testing::Values(IntegratorKind::Path, IntegratorKind::Whitted),
                         [](const auto& info) {
                           return std::string(info.param == IntegratorKind::Path ? "Path" : "Whitted");
                         });

TEST(ThinLens, FocusPlaneStaysSharpAndNearPointBlurs) {
  // A small square on the focus plane (z = 5, left) and one nearer (z = 2.5,
  // right). A point at depth z in a lens of radius R focused at f blurs
  // into a disk of radius R |f - z| / z on the focus plane: 0.5 * 2.5 / 2.5
  // = 0.5 there, 0.1 of the half-view of 5, so 0.1 * 100 = 10 pixels on a
  // 200-pixel image. A uniform disk of radius rho adds rho^2 / 2 to the
  // squared RMS radius of the square's own picture.
  SceneDesc d;
  look_forward(d);
  add_square(d, -2.5, 0.0, 5.0, 0.2, glow(d, Color(1.0), false));  // 4 px wide
  add_square(d, 1.25, 0.0, 2.5, 0.1, glow(d, Color(1.0), false));  // 4 px wide
  const int n = 200;
  RenderSettings s = settings(IntegratorKind::Path, n, n, 128);
  Film pinhole = render_scene(d, s);
  d.camera.aperture_radius = 0.5;
  d.camera.focus_distance = 5.0;
  Film lens = render_scene(d, s);
  Blob far0 = measure(pinhole, 1, 0, n / 2), far1 = measure(lens, 1, 0, n / 2);
  Blob near0 = measure(pinhole, 1, n / 2, n), near1 = measure(lens, 1, n / 2, n);
  ASSERT_GT(far0.energy, 0.0);
  ASSERT_GT(near0.energy, 0.0);
  std::printf("in focus: rms %.3f -> %.3f px; near: rms %.3f -> %.3f px (predicted %.3f)\n", far0.rms,
              far1.rms, near0.rms, near1.rms, std::sqrt(near0.rms * near0.rms + 50.0));
  // In focus: the same picture (energy, place and size).
  EXPECT_NEAR(far1.energy / far0.energy, 1.0, 0.02);
  EXPECT_NEAR(far1.rms, far0.rms, 0.1);
  EXPECT_NEAR(far1.cx, far0.cx, 0.1);
  // Out of focus: blurred by the predicted disk, same energy and centre.
  const double rho = 10.0;
  EXPECT_NEAR(near1.energy / near0.energy, 1.0, 0.02);
  EXPECT_NEAR(near1.rms, std::sqrt(near0.rms * near0.rms + rho * rho / 2), 0.3);
  EXPECT_NEAR(near1.cx, near0.cx, 0.3);
}

// ---- AOVs ------------------------------------------------------------------

// A camera 2 above the plane y = 0 looking straight down at a 4 x 4 square
// of it (perspective, 90 degrees) whose left half is the floor: x < 0.
SceneDesc aov_scene(bool pov) {
  SceneDesc d;
  d.camera.kind = CameraDesc::Kind::Perspective;
  d.camera.location = Vec3(0, 2, 0);
  d.camera.direction = Vec3(0, -1, 0);
  d.camera.right = Vec3(2, 0, 0);
  d.camera.up = Vec3(0, 0, 2);
  MaterialDesc m;
  if (pov) {
    m.pigment = PigmentDesc::solid(Color(0.2, 0.4, 0.6));
  } else {
    auto p = std::make_shared<PbrMaterialDesc>();
    p->base_color = Vec4(0.2, 0.4, 0.6, 1.0);
    p->metallic = 0.0;
    p->double_sided = true;
    m.pbr = p;
    PhysicalLightDesc l;
    l.position = Vec3(0, 3, 0);
    d.physical_lights.push_back(l);
  }
  MeshDesc mesh;
  mesh.positions = {{-10, 0, -10}, {0, 0, -10}, {0, 0, 10}, {-10, 0, 10}};
  mesh.indices = {0, 2, 1, 0, 3, 2};
  d.meshes.push_back(mesh);
  ObjectDesc o;
  o.shape = MeshRefDesc{0};
  o.material = d.add_material(m);
  d.objects.push_back(o);
  return d;
}

class AovBoth : public CameraBoth {};

TEST_P(AovBoth, DepthNormalAlbedoOfAKnownPlane) {
  SceneDesc d = aov_scene(pov());
  const int n = 20;
  RenderSettings s = settings(GetParam(), n, n, 4);
  AovBuffers aov;
  aov.want_depth = aov.want_normal = aov.want_albedo = true;
  s.aovs = &aov;
  render_scene(d, s);
  ASSERT_EQ(aov.depth.size(), size_t(n * n));
  ASSERT_EQ(aov.normal.size(), size_t(3 * n * n));
  ASSERT_EQ(aov.albedo.size(), size_t(3 * n * n));
  for (int y = 0; y < n; ++y) {
    // Left half (x < n/2): the floor, 2 ahead along the forward axis
    // everywhere (depth is planar, not the ray length), normal +y.
    for (int x : {0, n / 2 - 2}) {
      size_t i = size_t(y) * n + size_t(x);
      EXPECT_NEAR(aov.depth[i], 2.0, 1e-4) << x << "," << y;
      EXPECT_NEAR(aov.normal[3 * i + 1], 1.0, 1e-4);
      EXPECT_NEAR(aov.normal[3 * i + 0], 0.0, 1e-4);
      EXPECT_NEAR(aov.albedo[3 * i + 0], 0.2, 1e-4);
      EXPECT_NEAR(aov.albedo[3 * i + 1], 0.4, 1e-4);
      EXPECT_NEAR(aov.albedo[3 * i + 2], 0.6, 1e-4);
    }
    // Right half: nothing.
    size_t i = size_t(y) * n + size_t(n - 1);
    EXPECT_EQ(aov.depth[i], 1e10f);
    EXPECT_EQ(aov.normal[3 * i + 1], 0.0f);
    EXPECT_EQ(aov.albedo[3 * i + 0], 0.0f);
  }
}

TEST_P(AovBoth, OnlyWhatIsAskedForAndImageUnchanged) {
  SceneDesc d = aov_scene(pov());
  RenderSettings s = settings(GetParam(), 16, 16, 4);
  Film plain = render_scene(d, s);
  AovBuffers aov;
  aov.want_depth = true;
  s.aovs = &aov;
  Film with = render_scene(d, s);
  EXPECT_EQ(aov.depth.size(), size_t(16 * 16));
  EXPECT_TRUE(aov.normal.empty());
  EXPECT_TRUE(aov.albedo.empty());
  EXPECT_EQ(plain.pixels(), with.pixels());  // the passes do not disturb the samples
}

INSTANTIATE_TEST_SUITE_P(Integrators, AovBoth,
                         ::testing::Values(IntegratorKind::Path, IntegratorKind::Whitted),
                         [](const auto& info) {
                           return std::string(info.param == IntegratorKind::Path ? "Path" : "Whitted");
                         });

}  // namespace
}  // namespace lucent
