// Image comparison: error statistics, SSIM and a viewable error heatmap, all
// computed on the R, G and B channels of 0..1 values (alpha is ignored).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "core/image/image.h"

namespace lucent {

struct ImageDiff {
  int width = 0, height = 0;
  double rmse = 0.0;
  std::optional<double> psnr;    // 10 log10(1 / MSE) in dB; empty when the images are identical
  double mean_abs = 0.0;         // mean |a - b| over all R, G, B values
  double max_abs = 0.0;          // largest |a - b|
  int max_x = -1, max_y = -1;    // first pixel (scan order) with that largest error; -1 if none
  int64_t differing_pixels = 0;  // pixels where R, G or B differ at all
  double frac_over_1 = 0.0;      // fraction of R, G, B values with |a - b| > 1/255
  double frac_over_2 = 0.0;      // ... > 2/255
  double pixels_over_2 = 0.0;    // fraction of pixels whose largest R, G, B error is > 2/255
  std::array<double, 3> frac_over_1_channels{};  // the same per channel (R, G, B)
  std::array<double, 3> frac_over_2_channels{};
  double ssim = 1.0;  // mean of the three channel SSIMs
  std::array<double, 3> ssim_channels{1.0, 1.0, 1.0};

  bool identical() const { return !psnr.has_value(); }
};

// Compares two images of the same size (lucent::Error otherwise). A
// non-finite value counts as an error of 1 unless both images hold the same
// non-finite value there.
ImageDiff compare_images(const Image& a, const Image& b);

// Fraction of R, G, B values whose |a - b| exceeds `threshold_255` / 255
// (a tolerance of 1e-3 / 255 absorbs float rounding of 8-bit steps).
// `per_channel`, when given, receives the fraction for each of R, G and B.
double fraction_over(const Image& a, const Image& b, double threshold_255,
                     std::array<double, 3>* per_channel = nullptr);

// Fraction of pixels whose largest R, G, B error exceeds `threshold_255` / 255
// (the same slack as fraction_over).
double pixel_fraction_over(const Image& a, const Image& b, double threshold_255);

// Mean SSIM of one channel (Wang et al. 2004: 11x11 Gaussian window, sigma 1.5,
// C1 = 0.01^2, C2 = 0.03^2, windows wholly inside the image). Images smaller
// than the window use a window cut to the image size.
double ssim_channel(const Image& a, const Image& b, int channel);

// A heatmap of the per-pixel largest R, G, B error: black where the images
// agree, through a dark-purple / red / orange / yellow ramp, to white at an
// error of `scale` (0..1 units) and above. The result holds linear RGBA meant
// for write_image, so the file shows the ramp's colours.
Image diff_heatmap(const Image& a, const Image& b, double scale);

}  // namespace lucent
