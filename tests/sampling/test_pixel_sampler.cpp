// Tests for the pixel sampler with synthetic trace functions: centre sampling,
// POV-Ray method 1 decisions (hand-derived supersampled sets, block-boundary
// asymmetry, comparison against already-supersampled neighbours, gamma and
// transmit in the distance), grid positions, averaging, POV-Ray's jitter, and
// stratified sampling's determinism and block-order independence.
#include "core/sampling/pixel_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <utility>
#include <vector>

#include "core/base/error.h"
#include "core/sampling/pov_jitter.h"

namespace lucent {
namespace {

using Mode = AaSettings::Mode;
using Pixel = std::pair<int, int>;  // (x, y)

// Records every sample position a render asks for.
struct Recorder {
  template <typename F>
  explicit Recorder(F f) : colour(f) {}
  std::function<SampleColor(double, double)> colour;
  std::vector<Vec2> positions;
  TraceSampleFn fn() {
    return [this](double fx, double fy) {
      positions.push_back(Vec2(fx, fy));
      return colour(fx, fy);
    };
  }
  // Samples per pixel. A pixel is traced once for itself and at most twice
  // more as the frame of neighbouring blocks; a supersampled one gets n^2 more.
  std::map<Pixel, int> per_pixel() const {
    std::map<Pixel, int> out;
    for (const Vec2& p : positions) ++out[{int(std::floor(p.x)), int(std::floor(p.y))}];
    return out;
  }
  std::set<Pixel> supersampled() const {
    std::set<Pixel> out;
    for (const auto& [px, n] : per_pixel())
      if (n > 3) out.insert(px);
    return out;
  }
  std::vector<Vec2> in_pixel(int x, int y) const {
    std::vector<Vec2> out;
    for (const Vec2& p : positions)
      if (std::floor(p.x) == x && std::floor(p.y) == y) out.push_back(p);
    return out;
  }
};

Film render_all(const AaSettings& s, int w, int h, const TraceSampleFn& fn,
                SamplerCounts* c = nullptr) {
  Film film(w, h);
  SamplerCounts counts;
  for (const BlockRect& b : make_blocks(w, h, s.block_size)) render_block(s, b, fn, film, counts);
  if (c) *c = counts;
  return film;
}

AaSettings adaptive(int block_size = 32, int depth = 3) {
  AaSettings s;
  s.mode = Mode::Adaptive;
  s.block_size = block_size;
  s.depth = depth;
  return s;
}

SampleColor grey(double v, double transmit = 0.0) {
  return SampleColor(v, v, v, transmit);
}

std::set<Pixel> columns(std::initializer_list<int> xs, int height) {
  std::set<Pixel> out;
  for (int x : xs)
    for (int y = 0; y < height; ++y) out.insert({x, y});
  return out;
}

TEST(PixelSampler, MakeBlocksTilesFromTopLeft) {
  const auto blocks = make_blocks(10, 7, 4);
  ASSERT_EQ(blocks.size(), 6u);
  EXPECT_EQ(blocks[0].x0, 0);
  EXPECT_EQ(blocks[2].x0, 8);
  EXPECT_EQ(blocks[2].x1, 10);
  EXPECT_EQ(blocks[5].y0, 4);
  EXPECT_EQ(blocks[5].y1, 7);
  EXPECT_EQ(make_blocks(10, 7, 2).size(), 6u);  // raised to 4, as POV-Ray does
}

TEST(PixelSampler, CentreModeSamplesExactlyAtCentres) {
  Recorder rec{[](double fx, double fy) { return SampleColor(fx, fy, 0.5, fx > 3 ? 1.7 : 0.25); }};
  AaSettings s;
  s.block_size = 3;
  SamplerCounts counts;
  const Film film = render_all(s, 5, 4, rec.fn(), &counts);
  EXPECT_EQ(counts.camera_samples, 20u);
  EXPECT_EQ(counts.supersampled_pixels, 0u);
  std::set<Pixel> seen;
  for (const Vec2& p : rec.positions) {
    EXPECT_EQ(p.x - std::floor(p.x), 0.5);
    EXPECT_EQ(p.y - std::floor(p.y), 0.5);
    seen.insert({int(p.x), int(p.y)});
  }
  EXPECT_EQ(seen.size(), 20u);
  EXPECT_FLOAT_EQ(film.get(2, 1).x, 2.5f);
  EXPECT_FLOAT_EQ(film.get(2, 1).y, 1.5f);
  EXPECT_FLOAT_EQ(film.get(2, 1).w, 0.75f);  // alpha = 1 - transmit
  EXPECT_FLOAT_EQ(film.get(4, 1).w, 0.0f);   // transmit clamped to 1
}

TEST(PixelSampler, AdaptiveConstantImageSupersamplesNothing) {
  Recorder rec{[](double, double) { return SampleColor(0.3, 0.6, 0.9, 0.0); }};
  SamplerCounts counts;
  const Film film = render_all(adaptive(4), 10, 7, rec.fn(), &counts);
  EXPECT_EQ(counts.supersampled_pixels, 0u);
  EXPECT_EQ(counts.aa_samples, 0u);
  // Every block also traces its own width above and its own height to the left.
  uint64_t expected = 0;
  for (const BlockRect& b : make_blocks(10, 7, 4))
    expected += uint64_t(b.x1 - b.x0) * (b.y1 - b.y0) + (b.x1 - b.x0) + (b.y1 - b.y0);
  EXPECT_EQ(counts.camera_samples, expected);
  EXPECT_FLOAT_EQ(film.get(9, 6).z, 0.9f);
  EXPECT_FLOAT_EQ(film.get(9, 6).w, 1.0f);
}

TEST(PixelSampler, AdaptiveFrameIsTracedOutsideTheImageButNotTheCorner) {
  Recorder rec{[](double, double) { return grey(0.5); }};
  AaSettings s = adaptive();
  Film film(3, 2);
  SamplerCounts counts;
  render_block(s, BlockRect{0, 0, 3, 2}, rec.fn(), film, counts);
  std::set<std::pair<double, double>> pos;
  for (const Vec2& p : rec.positions) pos.insert({p.x, p.y});
  EXPECT_EQ(pos.size(), 11u);  // 6 pixels + 3 above + 2 to the left
  for (double x : {0.5, 1.5, 2.5}) EXPECT_TRUE(pos.count({x, -0.5}));
  for (double y : {0.5, 1.5}) EXPECT_TRUE(pos.count({-0.5, y}));
  EXPECT_FALSE(pos.count({-0.5, -0.5}));
}

// Black left of fx = 4.3, white from there: the edge crosses pixel 4, whose
// centre (4.5) is white. Pixel 4's 3x3 grid has one black column, so its
// supersampled value is 7/10; that value differs from white by 3 * (1 -
// 0.7^0.4) = 0.40 after gamma 2.5, so pixel 5 is supersampled too (as the
// right neighbour of an already-supersampled pixel), and pixel 6 is not
// (pixel 5's grid is all white). With one block covering the row, pixel 3 is
// supersampled as pixel 4's left neighbour; with 4-pixel blocks pixel 3 is the
// frame column of the block that holds pixel 4, so it is not.
SampleColor vertical_edge(double fx, double) {
  return grey(fx < 4.3 ? 0.0 : 1.0);
}

TEST(PixelSampler, AdaptiveVerticalEdgeInsideOneBlock) {
  Recorder rec{vertical_edge};
  SamplerCounts counts;
  const Film film = render_all(adaptive(16), 10, 6, rec.fn(), &counts);
  EXPECT_EQ(rec.supersampled(), columns({3, 4, 5}, 6));
  EXPECT_EQ(counts.supersampled_pixels, 18u);
  EXPECT_EQ(counts.aa_samples, 18u * 9u);
  for (int y = 0; y < 6; ++y) {
    EXPECT_FLOAT_EQ(film.get(3, y).x, 0.0f);
    EXPECT_FLOAT_EQ(film.get(4, y).x, 0.7f);
    EXPECT_FLOAT_EQ(film.get(5, y).x, 1.0f);
  }
}

TEST(PixelSampler, AdaptiveVerticalEdgeOnBlockBoundary) {
  Recorder rec{vertical_edge};
  SamplerCounts counts;
  const Film film = render_all(adaptive(4), 10, 6, rec.fn(), &counts);
  EXPECT_EQ(rec.supersampled(), columns({4, 5}, 6));
  EXPECT_EQ(counts.supersampled_pixels, 12u);
  EXPECT_FLOAT_EQ(film.get(4, 5).x, 0.7f);
}

// A single white pixel (1, 1) on black: the "cross" of it and its four
// neighbours is supersampled, the diagonal ones are not.
TEST(PixelSampler, AdaptiveSinglePixelSupersamplesACross) {
  Recorder rec{[](double fx, double fy) {
    return grey(fx >= 1 && fx < 2 && fy >= 1 && fy < 2 ? 1.0 : 0.0);
  }};
  render_all(adaptive(), 3, 3, rec.fn());
  const std::set<Pixel> cross{{1, 0}, {0, 1}, {1, 1}, {2, 1}, {1, 2}};
  EXPECT_EQ(rec.supersampled(), cross);
  for (const auto& [pixel, n] : rec.per_pixel()) {
    if (pixel.first >= 0 && pixel.second >= 0) {
      EXPECT_EQ(n, cross.count(pixel) ? 10 : 1) << pixel.first << "," << pixel.second;
    }
  }
}

TEST(PixelSampler, AdaptiveGridPositionsAndCountPerPixel) {
  for (int depth : {1, 2, 3, 4, 9, 12, 0}) {
    const int n = std::clamp(depth, 1, 9);
    Recorder rec{[](double fx, double fy) { return grey(fx >= 1 && fy >= 1 ? 1.0 : 0.0); }};
    render_all(adaptive(32, depth), 2, 2, rec.fn());
    const std::vector<Vec2> samples = rec.in_pixel(1, 1);
    ASSERT_EQ(samples.size(), size_t(n * n + 1)) << "depth " << depth;
    EXPECT_EQ(samples[0], Vec2(1.5, 1.5));  // the centre comes first
    const std::vector<Vec2> grid(samples.begin() + 1, samples.end());
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const Vec2 p = grid[size_t(j * n + i)];  // row-major, top row first
        EXPECT_NEAR(p.x, 1.0 + (i + 0.5) / n, 1e-12);
        EXPECT_NEAR(p.y, 1.0 + (j + 0.5) / n, 1e-12);
      }
    }
  }
}

TEST(PixelSampler, AdaptiveAveragesCentreAndGrid) {
  // r has a hard step to trigger supersampling; g and b ramp gently.
  auto colour = [](double fx, double fy) {
    return SampleColor(fx >= 2 ? 1.0 : 0.0, 0.01 * fx, 0.02 * fy, 0.1 * fx);
  };
  Recorder rec{colour};
  const Film film = render_all(adaptive(32, 4), 4, 3, rec.fn());
  glm::dvec4 sum(0.0);
  const std::vector<Vec2> samples = rec.in_pixel(2, 1);
  ASSERT_EQ(samples.size(), 17u);  // the centre and a 4 x 4 grid
  for (const Vec2& p : samples) sum += colour(p.x, p.y);
  const glm::vec4 px = film.get(2, 1);
  EXPECT_NEAR(px.y, sum.y / 17, 1e-6);
  EXPECT_NEAR(px.z, sum.z / 17, 1e-6);
  EXPECT_NEAR(px.w, 1.0 - sum.w / 17, 1e-6);
  EXPECT_NEAR(px.y, 0.01 * 2.5, 1e-6);  // a symmetric grid averages to the centre
}

TEST(PixelSampler, AdaptiveDistanceUsesEncodedColourWithoutUpperClip) {
  struct Case {
    double left, right, transmit, gamma, threshold;
    bool supersampled;
  };
  const Case cases[] = {
      {0.0, 0.05, 0.0, 2.5, 0.3, true},   // 3 * 0.05^0.4 = 0.91
      {0.0, 0.05, 0.0, 1.0, 0.3, false},  // linear: 0.15
      {1.0, 2.0, 0.0, 2.5, 0.3, true},    // 3 * (2^0.4 - 1) = 0.96: no clip at 1
      {-1.0, 0.0, 0.0, 2.5, 0.3, false},  // negatives encode as 0
      {0.5, 0.5, 0.5, 1.0, 0.5, true},    // transmit alone, and >= (not >)
      {0.5, 0.5, 0.4, 1.0, 0.5, false},
  };
  for (const Case& c : cases) {
    Recorder rec{[&](double fx, double) {
      return grey(fx < 1 ? c.left : c.right, fx < 1 ? 0 : c.transmit);
    }};
    AaSettings s = adaptive();
    s.gamma = c.gamma;
    s.threshold = c.threshold;
    SamplerCounts counts;
    render_all(s, 2, 1, rec.fn(), &counts);
    EXPECT_EQ(counts.supersampled_pixels > 0, c.supersampled) << c.left << " " << c.right;
  }
}

TEST(PixelSampler, AdaptiveJitterOffIsExactGridJitterOnFollowsPovRayHash) {
  auto colour = [](double fx, double fy) { return grey(fx + 0.3 * fy < 3.7 ? 0.0 : 1.0); };
  AaSettings s = adaptive(4);
  Recorder plain{colour};
  render_all(s, 6, 5, plain.fn());
  auto on_grid = [](double v) {  // centre or a 3 x 3 grid offset
    const double f = (v - std::floor(v)) * 6.0;
    return std::fabs(f - std::round(f)) < 1e-9 && int(std::round(f)) % 2 == 1;
  };
  for (const Vec2& p : plain.positions) EXPECT_TRUE(on_grid(p.x) && on_grid(p.y));
  s.jitter = true;
  s.jitter_amount = 0.8;
  Recorder jittered{colour}, again{colour};
  const Film a = render_all(s, 6, 5, jittered.fn());
  const Film b = render_all(s, 6, 5, again.fn());
  EXPECT_EQ(a.pixels(), b.pixels());
  EXPECT_EQ(jittered.positions, again.positions);
  // Each sample is a grid point plus POV-Ray's jitter of that point (in POV
  // coordinates, half a pixel up and left of ours) times amount / n. The
  // jitter is at most 0.5 * 0.8 / 3 < 1/6, so the grid point is the nearest.
  const double scale = double(0.8f) / 3.0;
  int moved = 0;
  for (const Vec2& q : jittered.positions) {
    const Vec2 cell = glm::floor(q);
    const Vec2 g = cell + (glm::floor((q - cell) * 3.0) + 0.5) / 3.0;
    if (q == g) continue;  // a centre sample: never jittered (the table has no 0)
    const Vec2 expect = g + pov_jitter_2d(g.x - 0.5, g.y - 0.5) * scale;
    EXPECT_NEAR(q.x, expect.x, 1e-12);
    EXPECT_NEAR(q.y, expect.y, 1e-12);
    ++moved;
  }
  EXPECT_GT(moved, 20);
  EXPECT_NE(a.pixels(), render_all(adaptive(4), 6, 5, colour).pixels());
}

TEST(PixelSampler, AdaptiveIndependentOfBlockOrder) {
  auto colour = [](double fx, double fy) {
    return SampleColor(std::sin(fx * 1.3) > 0.2 ? 1.0 : 0.1, fy > 4.2 ? 0.9 : 0.0, 0.2, 0.0);
  };
  AaSettings s = adaptive(4);
  s.jitter = true;
  Film forward(11, 9), backward(11, 9);
  SamplerCounts cf, cb;
  auto blocks = make_blocks(11, 9, 4);
  for (const BlockRect& b : blocks) render_block(s, b, colour, forward, cf);
  std::reverse(blocks.begin(), blocks.end());
  for (const BlockRect& b : blocks) render_block(s, b, colour, backward, cb);
  EXPECT_EQ(forward.pixels(), backward.pixels());
  EXPECT_EQ(cf.camera_samples, cb.camera_samples);
  EXPECT_GT(cf.supersampled_pixels, 0u);
}

TEST(PovJitter, TableAndPermutation) {
  const auto& t = pov_jitter_table();
  EXPECT_EQ(t[0], -0.5f);
  EXPECT_EQ(t[1], float(0.005890));
  EXPECT_EQ(t[3], float(-0.490234));
  EXPECT_EQ(t[20], float(-0.382813));  // an exact half, rounded away from zero
  EXPECT_EQ(t[128], float(-0.249969));
  EXPECT_EQ(t[255], float(0.001953));
  EXPECT_EQ(std::set<float>(t.begin(), t.end()).size(), 256u);
  for (float v : t) EXPECT_LE(std::fabs(v), 0.5f);
  const auto& p = pov_hash_permutation();
  EXPECT_EQ(std::set<uint16_t>(p.begin(), p.end()).size(), 4096u);
  EXPECT_EQ(*std::max_element(p.begin(), p.end()), 4095);
  // Regression values of the shuffle (validated through real POV-Ray renders).
  EXPECT_EQ(p[0], 2291);
  EXPECT_EQ(p[1], 2574);
  EXPECT_EQ(p[4095], 3088);
}

TEST(PixelSampler, StratifiedGridDeterministicAndBlockIndependent) {
  AaSettings s;
  s.mode = Mode::Stratified;
  s.spp = 5;  // rounded up to 3 x 3
  s.seed = 42;
  Recorder rec{[](double fx, double fy) { return grey(std::fmod(fx * 7.1 + fy * 3.3, 1.0)); }};
  SamplerCounts counts;
  s.block_size = 4;
  const Film a = render_all(s, 9, 7, rec.fn(), &counts);
  EXPECT_EQ(counts.camera_samples, 9u * 7u * 9u);
  // One sample in each of the 3 x 3 strata of every pixel.
  std::map<Pixel, std::set<Pixel>> strata;
  for (const Vec2& p : rec.positions) {
    const Pixel px{int(std::floor(p.x)), int(std::floor(p.y))};
    strata[px].insert({int((p.x - px.first) * 3), int((p.y - px.second) * 3)});
  }
  ASSERT_EQ(strata.size(), 63u);
  for (const auto& [px, cells] : strata) EXPECT_EQ(cells.size(), 9u);
  // Other block sizes, in reverse order: bit-identical.
  Film b(9, 7);
  auto blocks = make_blocks(9, 7, 5);
  std::reverse(blocks.begin(), blocks.end());
  SamplerCounts ignored;
  for (const BlockRect& blk : blocks) render_block(s, blk, rec.fn(), b, ignored);
  EXPECT_EQ(a.pixels(), b.pixels());
  // Another seed moves the samples.
  s.seed = 43;
  EXPECT_NE(render_all(s, 9, 7, rec.fn()).pixels(), a.pixels());
  // No jitter: stratum centres.
  s.jitter_amount = 0.0;
  Recorder centres{[](double, double) { return grey(0.25); }};
  const Film c = render_all(s, 2, 1, centres.fn());
  EXPECT_NEAR(centres.positions[0].x, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(centres.positions[4].y, 0.5, 1e-12);
  EXPECT_FLOAT_EQ(c.get(1, 0).x, 0.25f);
}

TEST(PixelSampler, RejectsBlocksOutsideTheFilm) {
  Film film(4, 4);
  SamplerCounts counts;
  auto fn = [](double, double) { return grey(0.0); };
  EXPECT_THROW(render_block(AaSettings{}, BlockRect{2, 0, 5, 4}, fn, film, counts), Error);
  render_block(AaSettings{}, BlockRect{2, 2, 2, 4}, fn, film, counts);  // empty: nothing
  EXPECT_EQ(counts.camera_samples, 0u);
}

}  // namespace
}  // namespace lucent
