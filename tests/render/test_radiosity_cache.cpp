// POV-Ray's irradiance cache (core/render/radiosity_cache.h, radiosity_pretrace.h):
// the per-depth settings and the direction pool, the octree finding every
// sample a query may use, a uniform sky cached exactly, the cache converging
// to the reference gather (--radiosity-reference) as error_bound falls, the
// same image for any thread count, and always_sample, nearest_count,
// maximum_reuse, error_bound, the pretrace passes and the adaptive pretrace
// changing what is done.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <tbb/global_control.h>

#include "core/render/radiosity_cache.h"
#include "core/render/radiosity_pretrace.h"
#include "core/render/renderer.h"

namespace lucent {
namespace {

MaterialDesc matte(Color pigment, double diffuse = 0.75) {
  MaterialDesc m;
  m.pigment = PigmentDesc::solid(pigment);
  m.finish.ambient = Color(0.0);
  m.finish.diffuse = diffuse;
  return m;
}

void add_box(SceneDesc& s, Vec3 a, Vec3 b, int material) {
  ObjectDesc o;
  o.shape = BoxDesc{a, b};
  o.material = material;
  s.objects.push_back(std::move(o));
}

// A small Cornell box (red left wall, green right wall, a block and a point
// light under the ceiling), seen from the open front.
SceneDesc cornell(int recursion_limit = 1) {
  SceneDesc s;
  int white = s.add_material(matte(Color(0.8)));
  int red = s.add_material(matte(Color(0.75, 0.12, 0.1)));
  int green = s.add_material(matte(Color(0.12, 0.6, 0.15)));
  add_box(s, {-1.05, -0.05, -1.05}, {1.05, 0.0, 1.05}, white);  // floor
  add_box(s, {-1.05, 2.0, -1.05}, {1.05, 2.05, 1.05}, white);   // ceiling
  add_box(s, {-1.05, 0.0, 1.0}, {1.05, 2.0, 1.05}, white);      // back
  add_box(s, {-1.05, 0.0, -1.05}, {-1.0, 2.0, 1.0}, red);
  add_box(s, {1.0, 0.0, -1.05}, {1.05, 2.0, 1.0}, green);
  add_box(s, {-0.6, 0.0, -0.1}, {0.0, 1.1, 0.5}, white);
  LightDesc l;
  l.position = {0.0, 1.85, -0.1};
  l.color = Color(1.1);
  s.lights.push_back(l);
  s.camera.location = {0.0, 1.0, -2.9};
  s.camera.direction = {0.0, 0.0, 1.6};
  RadiositySettings& r = s.globals.radiosity;
  r.enabled = true;
  r.recursion_limit = recursion_limit;
  r.count = 200;
  r.nearest_count = 5;
  r.error_bound = 0.5;
  r.pretrace_start = 0.08;
  r.pretrace_end = 0.04;
  return s;
}

Film render(const SceneDesc& s, int threads = 2, RenderStats* st = nullptr, bool reference = false,
            int w = 48, int h = 36) {
  RenderSettings rs;
  rs.width = w;
  rs.height = h;
  rs.threads = threads;
  rs.aa.block_size = 16;
  rs.radiosity_reference = reference;
  if (reference) rs.radiosity_samples = 4096;
  return render_scene(s, rs, st);
}

double psnr(const Film& a, const Film& b) {
  double sum = 0.0;
  size_t n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int c = 0; c < 3; ++c) {
        double d = std::clamp(double(a.get(x, y)[c]), 0.0, 1.0) -
                   std::clamp(double(b.get(x, y)[c]), 0.0, 1.0);
        sum += d * d;
        ++n;
      }
  return sum > 0.0 ? 10.0 * std::log10(double(n) / sum) : 1e9;
}

bool identical(const Film& a, const Film& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.pixels().data(), b.pixels().data(), a.pixels().size() * sizeof(glm::vec4)) ==
             0;
}

TEST(RadiosityCache, DepthSettingsArePovRays) {
  RadiositySettings rs;
  rs.count = 35;
  rs.nearest_count = 7;
  rs.recursion_limit = 4;
  rs.error_bound = 0.4;
  rs.brightness = 1.0;
  std::vector<RadiosityDepthSettings> d = radiosity_depth_settings(rs);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].rays, 35);
  EXPECT_EQ(d[1].rays, 17);
  EXPECT_EQ(d[2].rays, 8);
  EXPECT_EQ(d[3].rays, 5);  // never below 5
  EXPECT_EQ(d[0].reuse_count, 7);
  EXPECT_EQ(d[1].reuse_count, 2);
  EXPECT_EQ(d[2].reuse_count, 1);
  EXPECT_EQ(d[0].trace_level, 1);
  EXPECT_EQ(d[1].trace_level, 3);
  EXPECT_DOUBLE_EQ(d[1].weight, 0.25);
  EXPECT_DOUBLE_EQ(d[2].error_bound_factor, 4.0);
  EXPECT_DOUBLE_EQ(d[0].address_factor, 0.4);        // overfill 1
  EXPECT_DOUBLE_EQ(d[1].address_factor, 0.8 / 8.0);  // overfill 8
  EXPECT_DOUBLE_EQ(d[1].min_reuse, 2.0 * rs.minimum_reuse);
}

TEST(RadiosityCache, DirectionsAreTheHaltonCosineSet) {
  RadiosityDirections dirs(1600);
  ASSERT_EQ(dirs.size(), 1600u);
  // Entry 0 is Halton index 1: r^2 = 1/2, angle 2 pi / 3.
  EXPECT_NEAR(dirs[0].x, std::sqrt(0.5) * std::cos(2.0 * kPi / 3.0), 1e-12);
  EXPECT_NEAR(dirs[0].z, std::sqrt(0.5) * std::sin(2.0 * kPi / 3.0), 1e-12);
  EXPECT_NEAR(dirs[0].y, std::sqrt(0.5), 1e-12);
  // Cosine-weighted about +Y: E[y] = 2/3, E[y^2] = 1/2, unit length, none below.
  double ey = 0.0, ey2 = 0.0;
  for (size_t i = 0; i < dirs.size(); ++i) {
    EXPECT_NEAR(glm::length(dirs[i]), 1.0, 1e-12);
    EXPECT_GE(dirs[i].y, 0.0);
    ey += dirs[i].y;
    ey2 += dirs[i].y * dirs[i].y;
  }
  EXPECT_NEAR(ey / 1600.0, 2.0 / 3.0, 2e-3);
  EXPECT_NEAR(ey2 / 1600.0, 0.5, 2e-3);
  EXPECT_EQ(dirs[1600], dirs[0]);  // the pool repeats
}

TEST(RadiosityCache, OctreeVisitsEverySampleInReach) {
  // Samples of many sizes; a query must see every sample whose address
  // radius reaches it (the lookup's own test then decides), and nothing twice.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0), r(-4.0, 0.5);
  RadiosityOctree tree(Vec3(0.5, -0.2, 0.1));
  std::vector<RadiositySample> all;
  std::vector<double> radius;
  for (int i = 0; i < 2000; ++i) {
    RadiositySample s;
    s.point = {u(rng), u(rng), u(rng)};
    s.harmonic_mean = std::pow(10.0, r(rng));
    s.depth = i;  // an id
    all.push_back(s);
    radius.push_back(s.harmonic_mean);
    tree.insert(s, s.harmonic_mean);
  }
  for (int q = 0; q < 300; ++q) {
    Vec3 p(u(rng), u(rng), u(rng));
    std::vector<int> seen(all.size(), 0);
    tree.visit(p, 1.0, [&](const RadiositySample& s, double square) {
      ++seen[size_t(s.depth)];
      EXPECT_LT(square, s.harmonic_mean * s.harmonic_mean);
    });
    for (size_t i = 0; i < all.size(); ++i) {
      EXPECT_LE(seen[i], 1);
      if (glm::length(p - all[i].point) < radius[i] * 0.999) EXPECT_EQ(seen[i], 1) << i;
    }
  }
}

TEST(RadiosityCache, UniformSkyIsCachedExactly) {
  SceneDesc s;
  int m = s.add_material(matte(Color(0.8), 1.0));
  ObjectDesc floor;
  floor.shape = PlaneDesc{{0.0, 1.0, 0.0}, 0.0};
  floor.material = m;
  s.objects.push_back(floor);
  s.globals.background = ColorFT{Color(1.0, 0.5, 0.25), 0.0, 0.0};
  s.globals.radiosity.enabled = true;
  s.camera.location = {0.0, 1.0, -3.0};
  s.camera.direction = {0.0, -0.3, 1.0};
  RenderStats st;
  Film f = render(s, 2, &st);
  EXPECT_GT(st.radiosity_gathered, 0u);
  EXPECT_GT(st.radiosity_reused, st.radiosity_gathered);
  // Every sample sees the sky alone, so every blend of them is the sky: 0.8 x sky.
  for (int y = f.height() / 2 + 2; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      EXPECT_NEAR(f.get(x, y).r, 0.8, 1e-5);
      EXPECT_NEAR(f.get(x, y).g, 0.4, 1e-5);
      EXPECT_NEAR(f.get(x, y).b, 0.2, 1e-5);
    }
}

TEST(RadiosityCache, ConvergesToTheReferenceAsErrorBoundFalls) {
  // The reference: 4096 rays gathered at every point (its noise is far below
  // the cache's interpolation error at these bounds).
  SceneDesc s = cornell(1);
  Film reference = render(s, 2, nullptr, true);
  std::vector<double> bounds = {1.6, 0.8, 0.4, 0.2, 0.1};
  std::vector<double> db;
  std::vector<uint64_t> gathered;
  for (double b : bounds) {
    s.globals.radiosity.error_bound = b;
    s.globals.radiosity.count = 800;  // little noise per sample: the bound's effect shows
    s.globals.radiosity.nearest_count = 10;
    RenderStats st;
    db.push_back(psnr(render(s, 2, &st), reference));
    gathered.push_back(st.radiosity_gathered);
  }
  for (size_t i = 0; i < db.size(); ++i)
    std::printf("error_bound %.2f: %.2f dB, %llu samples\n", bounds[i], db[i],
                (unsigned long long)gathered[i]);
  for (size_t i = 1; i < db.size(); ++i) {
    EXPECT_GT(db[i], db[i - 1] - 0.5) << bounds[i];  // monotone, up to noise
    EXPECT_GT(gathered[i], gathered[i - 1]) << bounds[i];
  }
  EXPECT_GT(db.back(), db.front() + 6.0);
  EXPECT_GT(db.back(), 40.0);
}

TEST(RadiosityCache, SameImageForAnyThreadCount) {
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 4);
  SceneDesc s = cornell(2);
  s.globals.radiosity.count = 60;
  s.globals.radiosity.nearest_count = 5;
  s.globals.radiosity.pretrace_end = 0.02;
  RenderStats one_st, four_st;
  Film one = render(s, 1, &one_st), two = render(s, 2), three = render(s, 3),
       four = render(s, 4, &four_st);
  EXPECT_TRUE(identical(one, two));
  EXPECT_TRUE(identical(one, three));
  EXPECT_TRUE(identical(one, four));
  EXPECT_TRUE(identical(one, render(s, 2)));
  EXPECT_EQ(one_st.radiosity_gathered, four_st.radiosity_gathered);
  EXPECT_EQ(one_st.radiosity_rays, four_st.radiosity_rays);
  EXPECT_GT(one_st.radiosity_passes, 1);
}

TEST(RadiosityCache, TheOptionsChangeWhatIsDone) {
  SceneDesc base = cornell(1);
  base.globals.radiosity.count = 50;
  auto gathered = [&](const SceneDesc& s, RenderStats* out = nullptr) {
    RenderStats st;
    render(s, 2, &st);
    if (out) *out = st;
    return st.radiosity_gathered;
  };
  RenderStats base_st;
  const uint64_t plain = gathered(base, &base_st);
  ASSERT_GT(plain, 0u);

  SceneDesc s = base;
  s.globals.radiosity.always_sample = true;  // the final render gathers where reuse is short
  EXPECT_GT(gathered(s), plain);
  s = base;
  s.globals.radiosity.nearest_count = 20;  // more samples needed before reuse
  EXPECT_GT(gathered(s), plain);
  s = base;
  s.globals.radiosity.maximum_reuse = 0.02;  // small radii: samples reach less far
  EXPECT_GT(gathered(s), plain);
  s = base;
  s.globals.radiosity.error_bound = 0.2;
  EXPECT_GT(gathered(s), plain);
  s = base;
  s.globals.radiosity.pretrace_end = 0.01;  // 48 px wide: 3.84, 1.92 and 1 px (was 3.84, 1.92)
  RenderStats more;
  gathered(s, &more);
  EXPECT_EQ(base_st.radiosity_passes, 2);
  EXPECT_EQ(more.radiosity_passes, 3);
  EXPECT_GT(more.radiosity_pretrace_rays, base_st.radiosity_pretrace_rays);

  // Adaptive pretrace (nearest_count's second value): sub-blocks whose
  // queries already reuse that much stop early, so fewer pretrace rays.
  s = base;
  s.globals.radiosity.pretrace_end = 0.01;
  s.globals.radiosity.nearest_count = 10;
  RenderStats full, adaptive;
  gathered(s, &full);
  s.globals.radiosity.nearest_count_pretrace = 2;
  gathered(s, &adaptive);
  EXPECT_LT(adaptive.radiosity_pretrace_rays, full.radiosity_pretrace_rays);

  // The reference gathers at every point: no cache at all.
  RenderStats ref;
  render(base, 2, &ref, true);
  EXPECT_EQ(ref.radiosity_gathered, 0u);
  EXPECT_EQ(ref.radiosity_passes, 0);
  EXPECT_GT(ref.radiosity_rays, 10 * base_st.radiosity_rays);
}

TEST(RadiosityCache, PassesFollowPovRaysSizes) {
  RadiositySettings rs;
  rs.pretrace_start = 0.08;
  rs.pretrace_end = 0.04;
  RadiosityPasses p = radiosity_passes(rs, 320, 240);
  EXPECT_EQ(p.steps, 2);
  EXPECT_DOUBLE_EQ(p.start, 25.6);
  EXPECT_DOUBLE_EQ(p.end, 12.8);
  rs.pretrace_start = 0.04;
  rs.pretrace_end = 0.01;
  EXPECT_EQ(radiosity_passes(rs, 320, 240).steps, 3);  // 12.8, 6.4, 3.2
  rs.pretrace_end = 0.001;                             // below a pixel: stops at one pixel
  p = radiosity_passes(rs, 320, 240);
  EXPECT_DOUBLE_EQ(p.end, 1.0);
  EXPECT_EQ(p.steps, 5);  // 12.8, 6.4, 3.2, 1.6, 1
}

TEST(RadiosityCache, WavesCoverEveryBlockOnceAndGrow) {
  std::vector<BlockRect> blocks = make_blocks(320, 240, 32);
  std::vector<std::vector<int>> waves = radiosity_waves(blocks, 32);
  std::vector<int> seen(blocks.size(), 0);
  size_t last = 0;
  for (size_t i = 0; i < waves.size(); ++i) {
    for (int b : waves[i]) ++seen[size_t(b)];
    if (i >= 2 && i + 1 < waves.size()) EXPECT_EQ(waves[i].size(), 2 * last);
    last = waves[i].size();
  }
  for (int n : seen) EXPECT_EQ(n, 1);
  EXPECT_EQ(waves[0].size(), 1u);
}

}  // namespace
}  // namespace lucent
