// Relative-error statistics of linear HDR images and the box downsample used
// to compare Monte Carlo renders at a coarser resolution. Accumulates in double.
#include "core/image/hdr_metrics.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/base/error.h"

namespace lucent {

RelativeError relative_error(const Image& a, const Image& b, double epsilon) {
  if (!a.same_size(b))
    throw Error("images differ in size: " + a.size_str() + " vs " + b.size_str());
  if (a.empty()) throw Error("cannot compare empty images");
  if (!(epsilon > 0.0) || !std::isfinite(epsilon))
    throw Error("relative error epsilon must be a positive number");

  RelativeError r;
  r.epsilon = epsilon;
  double sum_abs = 0.0, sum_ref = 0.0, sum_rel = 0.0;
  std::array<double, 3> sum_a{}, sum_b{};
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) {
        double va = a.rgba(x, y, c), vb = b.rgba(x, y, c);
        bool fa = std::isfinite(va), fb = std::isfinite(vb);
        double ref = fb ? std::fabs(vb) : 0.0;
        double err;
        if (fa && fb) {
          err = std::fabs(va - vb);
          sum_a[size_t(c)] += va;
          sum_b[size_t(c)] += vb;
        } else if ((std::isnan(va) && std::isnan(vb)) || (!fa && !fb && va == vb)) {
          err = 0.0;
        } else {
          err = ref + 1.0;
          ++r.non_finite;
        }
        sum_abs += err;
        sum_ref += ref;
        sum_rel += err / (ref + epsilon);
      }
  double n = 3.0 * double(a.pixel_count());
  r.relative_l1 = sum_ref > 0.0 ? sum_abs / sum_ref : (sum_abs > 0.0 ? HUGE_VAL : 0.0);
  r.mean_relative = sum_rel / n;
  double total_a = 0.0, total_b = 0.0;
  for (size_t c = 0; c < 3; ++c) {
    r.bias_channels[c] = sum_b[c] != 0.0 ? sum_a[c] / sum_b[c] - 1.0 : 0.0;
    total_a += sum_a[c];
    total_b += sum_b[c];
  }
  r.bias = total_b != 0.0 ? total_a / total_b - 1.0 : 0.0;
  return r;
}

Image box_downsample(const Image& img, int block) {
  if (block < 1) throw Error("block size must be at least 1, got " + std::to_string(block));
  if (block == 1 || img.empty()) return img;
  int w = (img.width + block - 1) / block, h = (img.height + block - 1) / block;
  int ch = img.channels;
  Image out(w, h, ch, 0.0f);
  std::vector<double> acc(static_cast<size_t>(ch));
  for (int by = 0; by < h; ++by)
    for (int bx = 0; bx < w; ++bx) {
      std::fill(acc.begin(), acc.end(), 0.0);
      int count = 0;
      for (int y = by * block; y < std::min(img.height, (by + 1) * block); ++y)
        for (int x = bx * block; x < std::min(img.width, (bx + 1) * block); ++x) {
          for (int c = 0; c < ch; ++c) acc[size_t(c)] += img.at(x, y, c);
          ++count;
        }
      for (int c = 0; c < ch; ++c) out.at(bx, by, c) = float(acc[size_t(c)] / count);
    }
  return out;
}

}  // namespace lucent
