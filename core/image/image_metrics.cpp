// Image comparison metrics (RMSE, PSNR, threshold fractions, SSIM) and the
// error heatmap. Everything is accumulated in double precision.
#include "core/image/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/image/image_io.h"

namespace lucent {

namespace {

// Tolerance (in 1/255 units) when testing |a - b| > T/255, so that one 8-bit
// step read back as floats is never counted as "over 1".
constexpr double kThresholdSlack = 1e-3;

void check_sizes(const Image& a, const Image& b) {
  if (!a.same_size(b))
    throw Error("images differ in size: " + a.size_str() + " vs " + b.size_str());
  if (a.empty()) throw Error("cannot compare empty images");
}

// |a - b| for one value; non-finite values are maximally wrong unless equal.
double sample_error(float a, float b) {
  if (std::isfinite(a) && std::isfinite(b)) return std::fabs(double(a) - double(b));
  if (std::isnan(a) && std::isnan(b)) return 0.0;
  if (a == b) return 0.0;  // the same infinity
  return 1.0;
}

// Normalised 1D Gaussian of `size` taps, sigma 1.5, centred in the window.
std::vector<double> gaussian_taps(int size) {
  std::vector<double> taps(static_cast<size_t>(size));
  double centre = (size - 1) / 2.0, sum = 0.0;
  for (int i = 0; i < size; ++i) {
    double d = i - centre;
    taps[size_t(i)] = std::exp(-d * d / (2.0 * 1.5 * 1.5));
    sum += taps[size_t(i)];
  }
  for (double& t : taps) t /= sum;
  return taps;
}

// Separable "valid" filtering: output is (w - kx + 1) x (h - ky + 1).
std::vector<double> filter_valid(const std::vector<double>& src, int w, int h,
                                 const std::vector<double>& gx, const std::vector<double>& gy) {
  int kx = int(gx.size()), ky = int(gy.size());
  int ow = w - kx + 1, oh = h - ky + 1;
  std::vector<double> rows(size_t(ow) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < ow; ++x) {
      const double* s = src.data() + size_t(y) * size_t(w) + size_t(x);
      double acc = 0.0;
      for (int i = 0; i < kx; ++i) acc += gx[size_t(i)] * s[i];
      rows[size_t(y) * size_t(ow) + size_t(x)] = acc;
    }
  std::vector<double> out(size_t(ow) * size_t(oh));
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      double acc = 0.0;
      for (int j = 0; j < ky; ++j)
        acc += gy[size_t(j)] * rows[size_t(y + j) * size_t(ow) + size_t(x)];
      out[size_t(y) * size_t(ow) + size_t(x)] = acc;
    }
  return out;
}

// One channel of an image as doubles, non-finite values as 0.
std::vector<double> channel_plane(const Image& img, int channel) {
  std::vector<double> plane(img.pixel_count());
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      float v = img.rgba(x, y, channel);
      plane[size_t(y) * size_t(img.width) + size_t(x)] = std::isfinite(v) ? double(v) : 0.0;
    }
  return plane;
}

struct RampStop {
  double t, r, g, b;  // display (sRGB-encoded) colour at position t
};

// Dark to light, hue moving purple -> red -> orange -> yellow -> white.
constexpr RampStop kRamp[] = {
    {0.00, 0.00, 0.00, 0.00}, {0.20, 0.20, 0.03, 0.38}, {0.40, 0.55, 0.10, 0.45},
    {0.60, 0.88, 0.28, 0.22}, {0.80, 0.99, 0.65, 0.05}, {0.92, 1.00, 0.92, 0.45},
    {1.00, 1.00, 1.00, 1.00},
};

void ramp_colour(double t, double rgb[3]) {
  t = std::clamp(t, 0.0, 1.0);
  size_t i = 1;
  while (i + 1 < std::size(kRamp) && kRamp[i].t < t) ++i;
  const RampStop& lo = kRamp[i - 1];
  const RampStop& hi = kRamp[i];
  double f = (t - lo.t) / (hi.t - lo.t);
  rgb[0] = lo.r + f * (hi.r - lo.r);
  rgb[1] = lo.g + f * (hi.g - lo.g);
  rgb[2] = lo.b + f * (hi.b - lo.b);
}

}  // namespace

double fraction_over(const Image& a, const Image& b, double threshold_255,
                     std::array<double, 3>* per_channel) {
  check_sizes(a, b);
  std::array<int64_t, 3> count{};
  double limit = threshold_255 + kThresholdSlack;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c)
        if (sample_error(a.rgba(x, y, c), b.rgba(x, y, c)) * 255.0 > limit) ++count[size_t(c)];
  double n = double(a.pixel_count());
  if (per_channel)
    for (size_t c = 0; c < 3; ++c) (*per_channel)[c] = double(count[c]) / n;
  return double(count[0] + count[1] + count[2]) / (3.0 * n);
}

double pixel_fraction_over(const Image& a, const Image& b, double threshold_255) {
  check_sizes(a, b);
  int64_t count = 0;
  double limit = threshold_255 + kThresholdSlack;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      bool over = false;
      for (int c = 0; c < 3 && !over; ++c)
        over = sample_error(a.rgba(x, y, c), b.rgba(x, y, c)) * 255.0 > limit;
      if (over) ++count;
    }
  return double(count) / double(a.pixel_count());
}

double ssim_channel(const Image& a, const Image& b, int channel) {
  check_sizes(a, b);
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  int w = a.width, h = a.height;
  std::vector<double> gx = gaussian_taps(std::min(11, w));
  std::vector<double> gy = gaussian_taps(std::min(11, h));

  std::vector<double> x = channel_plane(a, channel), y = channel_plane(b, channel);
  std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  std::vector<double> mx = filter_valid(x, w, h, gx, gy), my = filter_valid(y, w, h, gx, gy);
  std::vector<double> mxx = filter_valid(xx, w, h, gx, gy), myy = filter_valid(yy, w, h, gx, gy);
  std::vector<double> mxy = filter_valid(xy, w, h, gx, gy);

  double sum = 0.0;
  for (size_t i = 0; i < mx.size(); ++i) {
    double sx = mxx[i] - mx[i] * mx[i], sy = myy[i] - my[i] * my[i];
    double sxy = mxy[i] - mx[i] * my[i];
    double num = (2.0 * mx[i] * my[i] + c1) * (2.0 * sxy + c2);
    double den = (mx[i] * mx[i] + my[i] * my[i] + c1) * (sx + sy + c2);
    sum += num / den;
  }
  return sum / double(mx.size());
}

ImageDiff compare_images(const Image& a, const Image& b) {
  check_sizes(a, b);
  ImageDiff d;
  d.width = a.width;
  d.height = a.height;
  double sum_sq = 0.0, sum_abs = 0.0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      bool differs = false;
      for (int c = 0; c < 3; ++c) {
        double e = sample_error(a.rgba(x, y, c), b.rgba(x, y, c));
        sum_sq += e * e;
        sum_abs += e;
        if (e > 0.0) differs = true;
        if (e > d.max_abs) {
          d.max_abs = e;
          d.max_x = x;
          d.max_y = y;
        }
      }
      if (differs) ++d.differing_pixels;
    }
  double n = 3.0 * double(a.pixel_count());
  double mse = sum_sq / n;
  d.rmse = std::sqrt(mse);
  d.mean_abs = sum_abs / n;
  if (mse > 0.0) d.psnr = 10.0 * std::log10(1.0 / mse);

  d.frac_over_1 = fraction_over(a, b, 1.0, &d.frac_over_1_channels);
  d.frac_over_2 = fraction_over(a, b, 2.0, &d.frac_over_2_channels);
  d.pixels_over_2 = pixel_fraction_over(a, b, 2.0);

  if (d.differing_pixels == 0) {
    d.ssim_channels = {1.0, 1.0, 1.0};
    d.ssim = 1.0;
  } else {
    for (int c = 0; c < 3; ++c) d.ssim_channels[size_t(c)] = ssim_channel(a, b, c);
    d.ssim = (d.ssim_channels[0] + d.ssim_channels[1] + d.ssim_channels[2]) / 3.0;
  }
  return d;
}

Image diff_heatmap(const Image& a, const Image& b, double scale) {
  check_sizes(a, b);
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw Error("heatmap scale must be a positive number");
  Image out(a.width, a.height, 4, 1.0f);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      double e = 0.0;
      for (int c = 0; c < 3; ++c) e = std::max(e, sample_error(a.rgba(x, y, c), b.rgba(x, y, c)));
      double rgb[3];
      ramp_colour(e / scale, rgb);
      // Stored linear, so that write_image's sRGB encoding shows the ramp colour.
      out.set(x, y, srgb_decode(float(rgb[0])), srgb_decode(float(rgb[1])),
              srgb_decode(float(rgb[2])), 1.0f);
    }
  return out;
}

}  // namespace lucent
