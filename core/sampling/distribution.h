// Piecewise-constant distributions for importance sampling: 1D over [0, 1)
// from non-negative weights, and 2D (a marginal over rows, a conditional per
// row) over [0, 1)^2, as pbrt's Distribution1D/2D. The environment map uses
// the 2D one with weights = luminance * sin(theta).
#pragma once

#include <vector>

#include "core/math/types.h"

namespace lucent {

class Distribution1D {
 public:
  Distribution1D() = default;
  explicit Distribution1D(std::vector<double> weights);

  // A continuous sample in [0, 1): returns x, its density and the cell.
  double sample(double u, double& pdf, int& cell) const;
  double pdf(double x) const;  // density at x in [0, 1)
  double total() const { return total_; }  // sum of weights / count (the mean)
  int count() const { return int(func_.size()); }

 private:
  std::vector<double> func_;
  std::vector<double> cdf_;  // count + 1 entries
  double total_ = 0.0;
};

class Distribution2D {
 public:
  Distribution2D() = default;
  // weights: rows of `width` values, `height` rows (row 0 = v in [0, 1/h)).
  Distribution2D(const std::vector<double>& weights, int width, int height);

  Vec2 sample(const Vec2& u, double& pdf) const;  // pdf over [0, 1)^2
  double pdf(const Vec2& uv) const;
  bool empty() const { return rows_.empty(); }

 private:
  std::vector<Distribution1D> rows_;
  Distribution1D marginal_;
};

}  // namespace lucent
