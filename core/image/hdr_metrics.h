// Comparison statistics for linear HDR renders (path tracer against Cycles):
// relative errors that do not assume a 0..1 range, and a box downsample that
// averages Monte Carlo noise away before comparing.
#pragma once

#include <array>
#include <cstdint>

#include "core/image/image.h"

namespace lucent {

// Relative error of a test image A against a reference B, over the R, G and
// B values of every pixel (alpha is ignored).
struct RelativeError {
  // sum |a - b| / sum |b|: the mean absolute error relative to the
  // reference's mean level. Dominated by the bright parts of the image.
  double relative_l1 = 0.0;
  // mean of |a - b| / (|b| + epsilon): every value weighs the same, dark ones
  // too; epsilon keeps black reference values from dividing by zero.
  double mean_relative = 0.0;
  double epsilon = 0.01;
  // sum a / sum b - 1 per channel and overall: a global brightness bias
  // (0 when the totals agree). 0 when the reference sums to 0.
  std::array<double, 3> bias_channels{};
  double bias = 0.0;
  // Values where A or B is NaN or infinite; each counts as |a - b| = |b| + 1
  // (and |a - b| / (|b| + epsilon) with that numerator), unless both hold the
  // same non-finite value.
  int64_t non_finite = 0;
};

// Compares A against the reference B (same size, else lucent::Error).
// epsilon must be positive and finite.
RelativeError relative_error(const Image& a, const Image& b, double epsilon = 0.01);

// Averages `block` x `block` pixel squares into one pixel (all channels). The
// result is ceil(w / block) x ceil(h / block); a partial square at the right
// or bottom edge averages the pixels it holds. Non-finite values propagate.
// block = 1 returns a copy; block < 1 is a lucent::Error.
Image box_downsample(const Image& img, int block);

}  // namespace lucent
