// Test helpers for the BSDF tests: directions from angles, the regularised
// incomplete gamma function (chi-square p-values), 2D adaptive Simpson
// integration over (cos theta, phi) and a chi-square goodness-of-fit test of
// a sampling routine against its pdf (as pbrt-v4 and Mitsuba 3 do it).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/math/types.h"

namespace lucent::test {

inline Vec3 spherical(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

inline Vec3 from_z_phi(double z, double phi) {
  double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// ln Gamma via std::lgamma; P(a, x) by its series, Q(a, x) by a Lentz
// continued fraction (Numerical Recipes' split at x = a + 1).
inline double gamma_p_series(double a, double x) {
  double sum = 1.0 / a, term = sum;
  for (int n = 1; n < 100000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-15) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

inline double gamma_q_fraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

// Regularised upper incomplete gamma Q(a, x) = 1 - P(a, x).
inline double gamma_q(double a, double x) {
  if (x <= 0.0) return 1.0;
  if (x < a + 1.0) return 1.0 - gamma_p_series(a, x);
  return gamma_q_fraction(a, x);
}

// P(chi^2 >= stat) for `dof` degrees of freedom.
inline double chi2_p_value(double stat, int dof) {
  return gamma_q(0.5 * dof, 0.5 * stat);
}

// Adaptive Simpson on [a, b], subdividing at least min_depth times.
inline double simpson_rec(const std::function<double(double)>& f, double a, double b, double fa,
                          double fm, double fb, double whole, double eps, int depth,
                          int min_depth) {
  double m = 0.5 * (a + b);
  double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  double flm = f(lm), frm = f(rm);
  double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  double delta = left + right - whole;
  if (depth <= 0 || (min_depth <= 0 && std::abs(delta) <= 15.0 * eps))
    return left + right + delta / 15.0;
  return simpson_rec(f, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1, min_depth - 1) +
         simpson_rec(f, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1, min_depth - 1);
}

inline double adaptive_simpson(const std::function<double(double)>& f, double a, double b,
                               double eps, int max_depth = 14, int min_depth = 3) {
  double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
  double whole = (b - a) / 6.0 * (fa + 4.0 * fm + fb);
  return simpson_rec(f, a, b, fa, fm, fb, whole, eps, max_depth, min_depth);
}

// The integral of density(w) over the solid angle z0 <= cos theta <= z1,
// phi0 <= phi <= phi1 (d omega = d cos theta d phi).
inline double integrate_bin(const std::function<double(const Vec3&)>& density, double z0, double z1,
                            double phi0, double phi1, double eps) {
  auto over_z = [&](double phi) {
    return adaptive_simpson([&](double z) { return density(from_z_phi(z, phi)); }, z0, z1,
                            eps / (phi1 - phi0));
  };
  return adaptive_simpson(over_z, phi0, phi1, eps);
}

struct Chi2Result {
  double stat = 0.0;
  int dof = 0;
  double p_value = 0.0;
  double pdf_integral = 0.0;  // the integral of pdf over the sphere
  int64_t produced = 0;       // samples that returned a direction
  std::string error;          // non-empty: a bin with samples and zero expectation
};

// sample(u_lobe, u, wi) -> bool; pdf(wi) -> double.
inline Chi2Result chi2_test(const std::function<bool(double, const Vec2&, Vec3&)>& sample,
                            const std::function<double(const Vec3&)>& pdf,
                            int64_t n_samples = 1000000, int n_cos = 32, int n_phi = 64,
                            uint64_t seed = 7, double min_expected = 5.0) {
  const int n_bins = n_cos * n_phi;
  std::vector<double> observed(n_bins, 0.0), expected(n_bins, 0.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Chi2Result r;
  for (int64_t k = 0; k < n_samples; ++k) {
    double ul = uni(rng);
    Vec2 u(uni(rng), uni(rng));
    Vec3 wi;
    if (!sample(ul, u, wi)) continue;
    ++r.produced;
    double z = std::clamp(wi.z, -1.0, 1.0);
    double phi = std::atan2(wi.y, wi.x);
    if (phi < 0.0) phi += 2.0 * kPi;
    int iz = std::min(n_cos - 1, static_cast<int>((z + 1.0) * 0.5 * n_cos));
    int ip = std::min(n_phi - 1, static_cast<int>(phi / (2.0 * kPi) * n_phi));
    observed[iz * n_phi + ip] += 1.0;
  }
  const double dz = 2.0 / n_cos, dphi = 2.0 * kPi / n_phi;
  for (int iz = 0; iz < n_cos; ++iz)
    for (int ip = 0; ip < n_phi; ++ip) {
      double v = integrate_bin(pdf, -1.0 + iz * dz, -1.0 + (iz + 1) * dz, ip * dphi,
                               (ip + 1) * dphi, 1e-9);
      r.pdf_integral += v;
      expected[iz * n_phi + ip] = v * static_cast<double>(n_samples);
    }
  // Pool the bins with small expectations, smallest first.
  std::vector<int> order(n_bins);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return expected[a] < expected[b]; });
  double pooled_obs = 0.0, pooled_exp = 0.0;
  int cells = 0;
  for (int idx : order) {
    double e = expected[idx], o = observed[idx];
    if (e <= 0.0) {
      if (o > 0.0) {
        std::ostringstream msg;
        msg << "bin " << idx << " has " << o << " samples but zero expected";
        r.error = msg.str();
      }
      continue;
    }
    if (e < min_expected || (pooled_exp > 0.0 && pooled_exp < min_expected)) {
      pooled_obs += o;
      pooled_exp += e;
      continue;
    }
    r.stat += (o - e) * (o - e) / e;
    ++cells;
  }
  if (pooled_exp > 0.0) {
    r.stat += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
    ++cells;
  }
  r.dof = cells - 1;
  r.p_value = r.dof > 0 ? chi2_p_value(r.stat, r.dof) : 1.0;
  return r;
}

// The Sidak-corrected per-test significance for an overall level alpha.
inline double sidak(double alpha, int n_tests) {
  return 1.0 - std::pow(1.0 - alpha, 1.0 / n_tests);
}

}  // namespace lucent::test
