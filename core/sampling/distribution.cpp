// Piecewise-constant 1D and 2D distributions (see distribution.h).
#include "core/sampling/distribution.h"

#include <algorithm>

namespace lucent {

Distribution1D::Distribution1D(std::vector<double> weights) : func_(std::move(weights)) {
  size_t n = func_.size();
  cdf_.assign(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) {
    double f = std::isfinite(func_[i]) && func_[i] > 0.0 ? func_[i] : 0.0;
    func_[i] = f;
    cdf_[i + 1] = cdf_[i] + f / double(n);
  }
  total_ = cdf_[n];
  if (total_ <= 0.0) {  // all zero: sample uniformly
    for (size_t i = 0; i <= n; ++i) cdf_[i] = double(i) / double(n);
    std::fill(func_.begin(), func_.end(), 1.0);
  } else {
    for (size_t i = 1; i <= n; ++i) cdf_[i] /= total_;
  }
}

double Distribution1D::sample(double u, double& pdf, int& cell) const {
  size_t n = func_.size();
  auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
  size_t i = size_t(std::clamp<ptrdiff_t>(it - cdf_.begin() - 1, 0, ptrdiff_t(n) - 1));
  cell = int(i);
  double norm = total_ > 0.0 ? total_ : 1.0;
  pdf = func_[i] / norm;
  double width = cdf_[i + 1] - cdf_[i];
  double du = width > 0.0 ? (u - cdf_[i]) / width : 0.5;
  return std::min((double(i) + std::clamp(du, 0.0, 1.0)) / double(n), 0x1.fffffffffffffp-1);
}

double Distribution1D::pdf(double x) const {
  if (func_.empty()) return 0.0;
  int i = std::clamp(int(x * double(func_.size())), 0, int(func_.size()) - 1);
  double norm = total_ > 0.0 ? total_ : 1.0;
  return func_[size_t(i)] / norm;
}

Distribution2D::Distribution2D(const std::vector<double>& weights, int width, int height) {
  std::vector<double> marginal(static_cast<size_t>(height), 0.0);
  rows_.reserve(size_t(height));
  for (int y = 0; y < height; ++y) {
    auto first = weights.begin() + ptrdiff_t(y) * width;
    rows_.emplace_back(std::vector<double>(first, first + width));
    marginal[size_t(y)] = rows_.back().total();
  }
  marginal_ = Distribution1D(std::move(marginal));
}

Vec2 Distribution2D::sample(const Vec2& u, double& pdf) const {
  double pdf_v, pdf_u;
  int row, col;
  double v = marginal_.sample(u.y, pdf_v, row);
  double x = rows_[size_t(row)].sample(u.x, pdf_u, col);
  pdf = pdf_v * pdf_u;
  return {x, v};
}

double Distribution2D::pdf(const Vec2& uv) const {
  if (rows_.empty()) return 0.0;
  int row = std::clamp(int(uv.y * double(rows_.size())), 0, int(rows_.size()) - 1);
  return marginal_.pdf(uv.y) * rows_[size_t(row)].pdf(uv.x);
}

}  // namespace lucent
