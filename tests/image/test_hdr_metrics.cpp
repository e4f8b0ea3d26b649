// Tests of the linear-HDR comparison statistics (relative L1, mean relative
// error, bias, non-finite values) and of the box downsample.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/base/error.h"
#include "core/image/hdr_metrics.h"

namespace lucent {
namespace {

// An HDR image with values spread over 0..8 (a few well above 1).
Image random_hdr(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::exponential_distribution<float> dist(1.0f);
  Image img(w, h, 4, 1.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = std::min(8.0f, dist(rng));
  return img;
}

TEST(RelativeError, IdenticalImagesHaveNone) {
  Image a = random_hdr(17, 9, 1);
  RelativeError r = relative_error(a, a);
  EXPECT_EQ(r.relative_l1, 0.0);
  EXPECT_EQ(r.mean_relative, 0.0);
  EXPECT_EQ(r.bias, 0.0);
  EXPECT_EQ(r.non_finite, 0);
}

TEST(RelativeError, UniformScaleGivesItsFactor) {
  Image b = random_hdr(20, 10, 2), a = b;
  for (float& v : a.pixels) v *= 1.1f;  // alpha too: it must be ignored
  RelativeError r = relative_error(a, b);
  EXPECT_NEAR(r.relative_l1, 0.1, 1e-6);
  EXPECT_NEAR(r.bias, 0.1, 1e-6);
  for (double c : r.bias_channels) EXPECT_NEAR(c, 0.1, 1e-6);
  // mean of 0.1 b / (b + 0.01): a little under 0.1.
  EXPECT_LT(r.mean_relative, 0.1);
  EXPECT_GT(r.mean_relative, 0.09);
}

TEST(RelativeError, ClosedFormOnTwoValues) {
  Image b(2, 1, 3, 0.0f), a(2, 1, 3, 0.0f);
  for (int c = 0; c < 3; ++c) {
    b.at(0, 0, c) = 1.0f;
    a.at(0, 0, c) = 1.5f;  // |a-b| = 0.5 on a reference of 1
    b.at(1, 0, c) = 0.0f;
    a.at(1, 0, c) = 0.02f;  // 0.02 on black
  }
  RelativeError r = relative_error(a, b, 0.01);
  EXPECT_NEAR(r.relative_l1, (0.5 + 0.02) / 1.0, 1e-6);
  EXPECT_NEAR(r.mean_relative, (0.5 / 1.01 + 0.02 / 0.01) / 2.0, 1e-5);
  EXPECT_NEAR(relative_error(a, b, 1.0).mean_relative, (0.5 / 2.0 + 0.02 / 1.0) / 2.0, 1e-6);
  EXPECT_NEAR(r.bias, 1.52 / 1.0 - 1.0, 1e-6);
}

TEST(RelativeError, IsNotSymmetric) {
  Image b(4, 4, 3, 1.0f), a(4, 4, 3, 2.0f);
  EXPECT_NEAR(relative_error(a, b).relative_l1, 1.0, 1e-9);
  EXPECT_NEAR(relative_error(b, a).relative_l1, 0.5, 1e-9);
}

TEST(RelativeError, BlackReferenceAndNonFiniteValues) {
  Image black(3, 3, 3, 0.0f);
  EXPECT_EQ(relative_error(black, black).relative_l1, 0.0);
  Image grey(3, 3, 3, 0.5f);
  EXPECT_TRUE(std::isinf(relative_error(grey, black).relative_l1));

  Image b(2, 2, 3, 1.0f), a = b;
  a.at(1, 1, 0) = std::numeric_limits<float>::quiet_NaN();
  a.at(0, 1, 2) = std::numeric_limits<float>::infinity();
  RelativeError r = relative_error(a, b);
  EXPECT_EQ(r.non_finite, 2);
  EXPECT_NEAR(r.relative_l1, 2.0 * 2.0 / 12.0, 1e-9);  // each counts |b| + 1 = 2
  Image c = a;  // the same NaN and infinity in both: no error
  EXPECT_EQ(relative_error(a, c).non_finite, 0);
  EXPECT_EQ(relative_error(a, c).relative_l1, 0.0);
}

TEST(RelativeError, BadInputThrows) {
  Image a(4, 4), b(4, 5);
  EXPECT_THROW(relative_error(a, b), Error);
  EXPECT_THROW(relative_error(Image(), Image()), Error);
  EXPECT_THROW(relative_error(a, a, 0.0), Error);
  EXPECT_THROW(relative_error(a, a, std::nan("")), Error);
}

TEST(BoxDownsample, AveragesBlocksAndPartialEdges) {
  Image img(5, 3, 1, 0.0f);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) img.at(x, y, 0) = float(x + 10 * y);
  Image d = box_downsample(img, 2);
  ASSERT_EQ(d.width, 3);
  ASSERT_EQ(d.height, 2);
  EXPECT_EQ(d.channels, 1);
  EXPECT_FLOAT_EQ(d.at(0, 0, 0), (0 + 1 + 10 + 11) / 4.0f);
  EXPECT_FLOAT_EQ(d.at(2, 0, 0), (4 + 14) / 2.0f);   // right edge: one column
  EXPECT_FLOAT_EQ(d.at(1, 1, 0), (22 + 23) / 2.0f);  // bottom edge: one row
  EXPECT_FLOAT_EQ(d.at(2, 1, 0), 24.0f);
  Image same = box_downsample(img, 1);
  EXPECT_EQ(same.pixels, img.pixels);
  EXPECT_THROW(box_downsample(img, 0), Error);
}

// Averaging independent noise over 4x4 blocks cuts its relative error by
// about sqrt(16) = 4: what makes moderate-spp renders comparable.
TEST(BoxDownsample, ReducesIndependentNoise) {
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.2f);
  Image ref(64, 64, 3, 1.0f), noisy = ref;
  for (float& v : noisy.pixels) v += noise(rng);
  double full = relative_error(noisy, ref).relative_l1;
  double blocked = relative_error(box_downsample(noisy, 4), box_downsample(ref, 4)).relative_l1;
  EXPECT_NEAR(full, 0.2 * std::sqrt(2.0 / M_PI), 0.01);  // E|N(0, s)| = s sqrt(2 / pi)
  EXPECT_NEAR(full / blocked, 4.0, 0.4);
}

}  // namespace
}  // namespace lucent
