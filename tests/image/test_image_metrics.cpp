// Tests of image comparison: error statistics, the 1/255 and 2/255 threshold
// fractions, SSIM (against a brute-force reference and closed forms), heatmap.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/image/image_io.h"
#include "core/image/image_metrics.h"
#include "tests/image/image_test_util.h"

namespace lucent {
namespace {

using test::random_8bit_image;

TEST(CompareImages, IdenticalImagesHaveNoError) {
  Image a = random_8bit_image(20, 15, 1);
  ImageDiff d = compare_images(a, a);
  EXPECT_EQ(d.rmse, 0.0);
  EXPECT_FALSE(d.psnr.has_value());
  EXPECT_TRUE(d.identical());
  EXPECT_EQ(d.mean_abs, 0.0);
  EXPECT_EQ(d.max_abs, 0.0);
  EXPECT_EQ(d.max_x, -1);
  EXPECT_EQ(d.max_y, -1);
  EXPECT_EQ(d.differing_pixels, 0);
  EXPECT_EQ(d.frac_over_1, 0.0);
  EXPECT_EQ(d.frac_over_2, 0.0);
  EXPECT_EQ(d.ssim, 1.0);
  EXPECT_EQ(ssim_channel(a, a, 1), 1.0);  // also without the shortcut
}

TEST(CompareImages, OneChangedPixelIsLocated) {
  Image a = random_8bit_image(16, 12, 2);
  Image b = a;
  float& g = b.at(5, 7, 1);
  g = g > 0.5f ? g - 3.0f / 255.0f : g + 3.0f / 255.0f;
  ImageDiff d = compare_images(a, b);
  EXPECT_EQ(d.width, 16);
  EXPECT_EQ(d.height, 12);
  EXPECT_EQ(d.max_x, 5);
  EXPECT_EQ(d.max_y, 7);
  EXPECT_NEAR(d.max_abs, 3.0 / 255.0, 1e-6);
  EXPECT_EQ(d.differing_pixels, 1);
  const double n = 16.0 * 12.0 * 3.0;
  EXPECT_NEAR(d.mean_abs, 3.0 / 255.0 / n, 1e-9);
  EXPECT_NEAR(d.rmse, std::sqrt((3.0 / 255.0) * (3.0 / 255.0) / n), 1e-9);
  ASSERT_TRUE(d.psnr.has_value());
  EXPECT_NEAR(*d.psnr, 10.0 * std::log10(n / ((3.0 / 255.0) * (3.0 / 255.0))), 1e-3);
  EXPECT_NEAR(d.frac_over_1, 1.0 / n, 1e-12);
  EXPECT_NEAR(d.frac_over_2, 1.0 / n, 1e-12);
  EXPECT_EQ(d.frac_over_1_channels[0], 0.0);
  EXPECT_NEAR(d.frac_over_1_channels[1], 1.0 / (16.0 * 12.0), 1e-12);
  EXPECT_EQ(d.frac_over_2_channels[2], 0.0);
  EXPECT_LT(d.ssim, 1.0);
  EXPECT_EQ(d.ssim_channels[0], 1.0);
  EXPECT_LT(d.ssim_channels[1], 1.0);
}

TEST(CompareImages, ConstantOffsetGivesClosedFormPsnr) {
  Image a(8, 8, 4, 0.3f), b(8, 8, 4, 0.4f);
  ImageDiff d = compare_images(a, b);
  EXPECT_NEAR(d.rmse, 0.1, 1e-6);
  EXPECT_NEAR(d.mean_abs, 0.1, 1e-6);
  ASSERT_TRUE(d.psnr.has_value());
  EXPECT_NEAR(*d.psnr, 20.0, 1e-4);  // 10 log10(1 / 0.01)
  EXPECT_EQ(d.differing_pixels, 64);
  EXPECT_EQ(d.max_x, 0);  // first in scan order
  EXPECT_EQ(d.max_y, 0);
}

// Steps of exactly one 8-bit level, as read from files, are not "over 1/255".
TEST(CompareImages, ThresholdFractionsAreStrictPerLevel) {
  Image a(254, 1, 4, 1.0f), b1 = a, b2 = a, b3 = a;
  for (int k = 0; k < 254; ++k)
    for (int c = 0; c < 3; ++c) {
      a.at(k, 0, c) = float(k) / 255.0f;
      b1.at(k, 0, c) = float(k + 1) / 255.0f;
      b2.at(k, 0, c) = float(k + 2 > 255 ? k - 2 : k + 2) / 255.0f;
      b3.at(k, 0, c) = c == 0 ? float(k + 1) / 255.0f : float(k) / 255.0f;
    }
  ImageDiff d1 = compare_images(a, b1);
  EXPECT_EQ(d1.frac_over_1, 0.0);
  EXPECT_EQ(d1.frac_over_2, 0.0);
  EXPECT_EQ(d1.differing_pixels, 254);
  ImageDiff d2 = compare_images(a, b2);
  EXPECT_EQ(d2.frac_over_1, 1.0);
  EXPECT_EQ(d2.frac_over_2, 0.0);
  EXPECT_EQ(fraction_over(a, b2, 1.9), 1.0);
  EXPECT_EQ(fraction_over(a, b2, 0.0), 1.0);
  EXPECT_EQ(fraction_over(a, b1, 0.5), 1.0);
  std::array<double, 3> per{};
  EXPECT_NEAR(fraction_over(a, b3, 0.5, &per), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(per[0], 1.0);
  EXPECT_EQ(per[1], 0.0);
  EXPECT_EQ(per[2], 0.0);
}

TEST(CompareImages, AlphaIsIgnored) {
  Image a(4, 4, 4, 0.5f), b = a;
  b.at(2, 2, 3) = 0.0f;
  EXPECT_TRUE(compare_images(a, b).identical());
}

TEST(CompareImages, NonFiniteValues) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Image a(3, 3, 4, 0.5f), b = a;
  a.at(1, 1, 0) = nan;
  b.at(1, 1, 0) = nan;
  EXPECT_TRUE(compare_images(a, b).identical());  // the same NaN in both
  b.at(1, 1, 0) = 0.5f;
  ImageDiff d = compare_images(a, b);
  EXPECT_EQ(d.max_abs, 1.0);
  EXPECT_EQ(d.max_x, 1);
  EXPECT_TRUE(std::isfinite(d.rmse));
  EXPECT_TRUE(std::isfinite(d.ssim));
}

TEST(CompareImages, SizeMismatchIsAnError) {
  try {
    compare_images(Image(4, 4), Image(4, 5));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("4x4 vs 4x5"), std::string::npos) << e.what();
  }
}

// Direct 11x11 windowed SSIM (no separable filtering) for one channel.
double brute_force_ssim(const Image& a, const Image& b, int c) {
  double g[11], sum = 0.0;
  for (int i = 0; i < 11; ++i) sum += g[i] = std::exp(-(i - 5) * (i - 5) / (2.0 * 1.5 * 1.5));
  double total = 0.0;
  int count = 0;
  for (int y0 = 0; y0 + 11 <= a.height; ++y0)
    for (int x0 = 0; x0 + 11 <= a.width; ++x0) {
      double mx = 0, my = 0, sxx = 0, syy = 0, sxy = 0;
      for (int j = 0; j < 11; ++j)
        for (int i = 0; i < 11; ++i) {
          double w = g[i] * g[j] / (sum * sum);
          double x = a.at(x0 + i, y0 + j, c), y = b.at(x0 + i, y0 + j, c);
          mx += w * x;
          my += w * y;
          sxx += w * x * x;
          syy += w * y * y;
          sxy += w * x * y;
        }
      sxx -= mx * mx;
      syy -= my * my;
      sxy -= mx * my;
      const double c1 = 1e-4, c2 = 9e-4;
      total += (2 * mx * my + c1) * (2 * sxy + c2) / ((mx * mx + my * my + c1) * (sxx + syy + c2));
      ++count;
    }
  return total / count;
}

TEST(Ssim, MatchesBruteForceWindowing) {
  Image a = random_8bit_image(23, 17, 5), b = random_8bit_image(23, 17, 6);
  for (size_t i = 0; i < a.pixels.size(); ++i)
    b.pixels[i] = 0.7f * a.pixels[i] + 0.3f * b.pixels[i];
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(ssim_channel(a, b, c), brute_force_ssim(a, b, c), 1e-9);
}

TEST(Ssim, ConstantImagesGiveLuminanceTerm) {
  // No variance: SSIM = (2 mu_x mu_y + C1) / (mu_x^2 + mu_y^2 + C1).
  const double expected = (2 * 0.5 * 0.6 + 1e-4) / (0.25 + 0.36 + 1e-4);  // 0.98361
  Image a(16, 16, 4, 0.5f), b(16, 16, 4, 0.6f);
  EXPECT_NEAR(compare_images(a, b).ssim, expected, 1e-6);
  Image small_a(5, 3, 4, 0.5f), small_b(5, 3, 4, 0.6f);  // smaller than the window
  EXPECT_NEAR(compare_images(small_a, small_b).ssim, expected, 1e-6);
  EXPECT_NEAR(compare_images(Image(1, 1, 4, 0.5f), Image(1, 1, 4, 0.6f)).ssim, expected, 1e-6);
}

TEST(Ssim, DecreasesWithNoise) {
  Image a = random_8bit_image(40, 30, 9);
  std::mt19937 rng(10);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  double previous = 1.0;
  for (float sigma : {0.01f, 0.03f, 0.1f, 0.3f, 0.6f}) {
    Image b = a;
    std::mt19937 r = rng;  // the same noise pattern, scaled
    for (float& v : b.pixels) v += sigma * noise(r);
    double s = compare_images(a, b).ssim;
    EXPECT_LT(s, previous) << "sigma " << sigma;
    EXPECT_GT(s, -1.0);
    previous = s;
  }
  EXPECT_LT(previous, 0.5);
}

TEST(Ssim, SmallImagesAreHandled) {
  Image a = random_8bit_image(4, 6, 11), b = random_8bit_image(4, 6, 12);
  double s = compare_images(a, b).ssim;
  EXPECT_TRUE(std::isfinite(s));
  EXPECT_LT(s, 1.0);
  EXPECT_GE(s, -1.0);
  EXPECT_EQ(ssim_channel(a, a, 0), 1.0);
}

double luminance(const Image& img, int x, int y) {
  return 0.2126 * img.at(x, y, 0) + 0.7152 * img.at(x, y, 1) + 0.0722 * img.at(x, y, 2);
}

TEST(Heatmap, BlackWhereEqualWhiteAtScale) {
  Image a(6, 1, 4, 0.2f), b = a;
  const double scale = 0.1;
  for (int x = 1; x < 6; ++x) b.at(x, 0, x % 3) += float(scale * x / 5.0 + (x == 5 ? 0.3 : 0.0));
  Image h = diff_heatmap(a, b, scale);
  ASSERT_EQ(h.width, 6);
  ASSERT_EQ(h.channels, 4);
  EXPECT_EQ(h.at(0, 0, 0), 0.0f);
  EXPECT_EQ(h.at(0, 0, 1), 0.0f);
  EXPECT_EQ(h.at(0, 0, 2), 0.0f);
  EXPECT_EQ(h.at(0, 0, 3), 1.0f);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(h.at(5, 0, c), 1.0, 1e-6);  // beyond scale: white
  for (int x = 1; x < 5; ++x) EXPECT_GT(luminance(h, x, 0), luminance(h, x - 1, 0)) << x;
  // Mid-range errors are coloured, not gray.
  EXPECT_GT(std::fabs(h.at(2, 0, 0) - h.at(2, 0, 2)), 0.05);
  EXPECT_THROW(diff_heatmap(a, b, 0.0), Error);
  EXPECT_THROW(diff_heatmap(a, Image(5, 1), 1.0), Error);
}

TEST(Heatmap, WritesAsTheRampColour) {
  // The heatmap is linear; written to PNG, white at scale reads back as 255.
  test::ScratchDir dir("heat");
  Image a(2, 1, 4, 0.0f), b = a;
  b.at(1, 0, 0) = 1.0f;
  write_image(dir.file("h.png"), diff_heatmap(a, b, 0.5));
  Image back = read_image(dir.file("h.png"));
  EXPECT_EQ(back.at(0, 0, 0), 0.0f);
  EXPECT_EQ(back.at(1, 0, 0), 1.0f);
  EXPECT_EQ(back.at(1, 0, 2), 1.0f);
}

}  // namespace
}  // namespace lucent
