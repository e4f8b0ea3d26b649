// Tests for the contrast-driven adaptive sampler (AaSettings::Mode::Contrast)
// with synthetic trace functions: a flat image costs one sample per pixel
// (plus each block's frame), a diagonal edge is found and converges to its
// exact pixel coverage, the rounds follow the contrast and the samples'
// agreement, the error falls with the threshold, and the image does not
// depend on the block order or size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "core/sampling/pixel_sampler.h"

namespace lucent {
namespace {

AaSettings contrast(double threshold, int depth = 3, int block_size = 16) {
  AaSettings s;
  s.mode = AaSettings::Mode::Contrast;
  s.threshold = threshold;
  s.depth = depth;
  s.block_size = block_size;
  s.gamma = 1.0;
  s.seed = 7;
  return s;
}

Film render_blocks(const AaSettings& s, int w, int h, const TraceSampleFn& fn,
                   SamplerCounts& counts, bool reverse = false) {
  Film film(w, h);
  std::vector<BlockRect> blocks = make_blocks(w, h, s.block_size);
  if (reverse) std::reverse(blocks.begin(), blocks.end());
  for (const BlockRect& b : blocks) render_block(s, b, fn, film, counts);
  return film;
}

// `hi` where x + y < `c`, `lo` elsewhere: a diagonal edge.
TraceSampleFn diagonal(double c, double hi = 1.0, double lo = 0.0) {
  return [=](double fx, double fy) {
    double v = fx + fy < c ? hi : lo;
    return SampleColor(v, v, v, 0.0);
  };
}

// The exact fraction of pixel (x, y) where x + y < c.
double diagonal_coverage(double c, int x, int y) {
  double k = c - x - y;  // the area of {(u, v) in [0,1]^2 : u + v < k}
  if (k <= 0.0) return 0.0;
  if (k >= 2.0) return 1.0;
  if (k <= 1.0) return 0.5 * k * k;
  return 1.0 - 0.5 * (2.0 - k) * (2.0 - k);
}

// Sum over the image of |pixel - exact box-filtered value| for diagonal().
double diagonal_error(const Film& film, double c, double hi, double lo) {
  double error = 0.0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      double a = diagonal_coverage(c, x, y);
      error += std::fabs(film.get(x, y).r - (a * hi + (1.0 - a) * lo));
    }
  return error;
}

TEST(ContrastSampler, FlatImageCostsOneSamplePerPixelAndItsFrame) {
  SamplerCounts counts;
  auto flat = [](double, double) { return SampleColor(0.5, 0.5, 0.5, 0.0); };
  Film film = render_blocks(contrast(0.1), 64, 48, flat, counts);
  EXPECT_EQ(counts.supersampled_pixels, 0u);
  EXPECT_EQ(counts.aa_samples, 0u);
  // Every pixel once, plus each 16x16 block's frame of neighbours.
  EXPECT_GE(counts.camera_samples, 64u * 48u);
  EXPECT_LE(counts.camera_samples, 64u * 48u * 3 / 2);
  EXPECT_FLOAT_EQ(film.get(10, 10).r, 0.5f);
}

TEST(ContrastSampler, FindsADiagonalEdgeAndConvergesToItsCoverage) {
  const int w = 48, h = 48;
  const double c = 40.37;
  SamplerCounts counts, centre_counts;
  Film film = render_blocks(contrast(0.1, 4), w, h, diagonal(c), counts);
  // Every pixel the edge crosses is refined: its neighbours differ by 3.
  EXPECT_GE(counts.supersampled_pixels, 40u);
  Film centres = render_blocks(AaSettings{}, w, h, diagonal(c), centre_counts);
  EXPECT_LT(diagonal_error(film, c, 1.0, 0.0), 0.2 * diagonal_error(centres, c, 1.0, 0.0));
}

TEST(ContrastSampler, LowerThresholdsGiveLessErrorForMoreSamples) {
  // A faint edge (0.55 against 0.5: a colour distance of 0.15): not refined
  // at 0.5, refined at 0.1, refined twice over at 0.02.
  const int w = 48, h = 48;
  const double c = 40.37, hi = 0.55, lo = 0.5;
  double previous_error = 1e9;
  uint64_t previous_samples = 0;
  for (double t : {0.5, 0.1, 0.02}) {
    SamplerCounts counts;
    Film film = render_blocks(contrast(t, 4), w, h, diagonal(c, hi, lo), counts);
    double error = diagonal_error(film, c, hi, lo);
    if (t == 0.5) EXPECT_EQ(counts.supersampled_pixels, 0u);
    else EXPECT_GE(counts.supersampled_pixels, 40u) << t;
    EXPECT_LT(error, previous_error) << t;
    EXPECT_GT(counts.camera_samples, previous_samples) << t;
    previous_error = error;
    previous_samples = counts.camera_samples;
  }
}

TEST(ContrastSampler, RoundsFollowTheContrastAndTheSamplesAgreement) {
  // One pixel brighter than the rest and flat inside. A mild difference
  // (0.05 grey: a colour distance of 0.15, within twice the threshold of 0.1)
  // stops after one 2x2 round, which shows it flat; a strong one (1.0) takes
  // a second round of 4x4 before it stops.
  for (double bright : {0.05, 1.0}) {
    std::map<std::pair<int, int>, int> per_pixel;
    TraceSampleFn fn = [&](double fx, double fy) {
      int x = int(std::floor(fx)), y = int(std::floor(fy));
      ++per_pixel[{x, y}];
      double v = (x == 5 && y == 5) ? bright : 0.0;
      return SampleColor(v, v, v, 0.0);
    };
    SamplerCounts counts;
    render_blocks(contrast(0.1, 4), 12, 12, fn, counts);
    const int expected = bright < 0.1 ? 1 + 4 : 1 + 4 + 16;
    EXPECT_EQ(per_pixel[std::make_pair(5, 5)], expected) << bright;
    EXPECT_EQ(per_pixel[std::make_pair(4, 4)], expected) << bright;  // a neighbour sees it too
    EXPECT_EQ(per_pixel[std::make_pair(0, 0)], 1) << bright;
  }
}

TEST(ContrastSampler, ImageIsIndependentOfBlockOrderAndSize) {
  auto rings = [](double fx, double fy) {
    double r = std::hypot(fx - 30.0, fy - 20.0);
    double v = std::fmod(r, 6.0) < 3.0 ? 0.9 : 0.1;
    return SampleColor(v, v * 0.5, 1.0 - v, 0.0);
  };
  SamplerCounts a, b, c;
  Film forward = render_blocks(contrast(0.1, 3, 16), 61, 43, rings, a);
  Film backward = render_blocks(contrast(0.1, 3, 16), 61, 43, rings, b, true);
  Film other = render_blocks(contrast(0.1, 3, 8), 61, 43, rings, c);
  for (int y = 0; y < 43; ++y)
    for (int x = 0; x < 61; ++x) {
      ASSERT_EQ(forward.get(x, y), backward.get(x, y)) << x << "," << y;
      ASSERT_EQ(forward.get(x, y), other.get(x, y)) << x << "," << y;
    }
  EXPECT_EQ(a.supersampled_pixels, c.supersampled_pixels);
}

}  // namespace
}  // namespace lucent
