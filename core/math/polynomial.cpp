// Real-root isolation and refinement for polynomials of degree <= 6; see
// polynomial.h for the method and the conventions.
#include "core/math/polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lucent {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kMaxRefineIterations = 200;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Horner's rule for p and p' together, and for sum |c[i]| |x|^i, which
// scales the rounding error of f (see polynomial_rounding_bound).
void evaluate_with_derivative(const double* c, int n, double x, double& f, double& df,
                              double& magnitude) {
  double ax = std::abs(x);
  f = c[n];
  df = 0.0;
  magnitude = std::abs(c[n]);
  for (int i = n - 1; i >= 0; --i) {
    df = df * x + f;
    f = f * x + c[i];
    magnitude = magnitude * ax + std::abs(c[i]);
  }
}

double rounding_bound(int n, double magnitude) {
  return 4.0 * std::max(n, 1) * kEps * magnitude;
}

bool opposite_signs(double a, double b) {
  return (a < 0.0) != (b < 0.0) && a != 0.0 && b != 0.0;
}

// A starting point for the root in [a, b] next to a critical point e
// (p'(e) = 0): the root of the Taylor parabola p(e) + p''(e) (x - e)^2 / 2 on
// the side `dir`. Exact for a quadratic and close for a nearby root; NaN when
// the parabola has no root there.
double start_from_critical_point(const double* c, int n, double e, double fe, double dir) {
  double d2 = 0.0, d1 = 0.0, f = c[n];
  for (int i = n - 1; i >= 0; --i) {
    d2 = d2 * e + d1;
    d1 = d1 * e + f;
    f = f * e + c[i];
  }
  double curvature = 2.0 * d2;  // p''(e)
  double q = -2.0 * fe / curvature;
  if (!(q >= 0.0)) return kNaN;
  return e + dir * std::sqrt(q);
}

// The one root of p in [a, b], where p is monotone and fa = p(a), fb = p(b)
// have opposite signs, starting from `start` when it lies inside. Newton's
// method within the bracket; a step that leaves the bracket, or that does not
// at least halve the step before last, is replaced by bisection, so the
// bracket always shrinks. It stops when Newton's step is below the spacing of
// doubles, or one step after the value has sunk into rounding noise (where no
// further digit can be trusted).
double refine_root(const double* c, int n, double a, double b, double fa, double fb, double start) {
  double x = start;
  if (!(x > a && x < b)) {
    x = a - fa * (b - a) / (fb - fa);  // secant
    if (!(x > a && x < b)) x = a + 0.5 * (b - a);
  }
  double step = b - a;
  double step_before = step;
  for (int iter = 0; iter < kMaxRefineIterations; ++iter) {
    double f, df, magnitude;
    evaluate_with_derivative(c, n, x, f, df, magnitude);
    if (f == 0.0) return x;
    const bool noise = std::abs(f) <= rounding_bound(n, magnitude);
    if ((f < 0.0) == (fa < 0.0)) {
      a = x;
      fa = f;
    } else {
      b = x;
    }
    double mid = a + 0.5 * (b - a);
    if (!(mid > a && mid < b)) return std::abs(fa) <= std::abs(f) ? a : b;  // bracket is 1 ulp
    double next = df != 0.0 ? x - f / df : mid;
    if (noise) return next > a && next < b ? next : x;
    if (!(next > a && next < b) || std::abs(2.0 * (x - next)) > std::abs(step_before)) {
      next = mid;
    }
    step_before = step;
    step = x - next;
    // Newton has converged when its step falls below the spacing of doubles.
    if (std::abs(step) <= 2.0 * kEps * std::abs(next) || next == x) return next;
    x = next;
  }
  return x;
}

// Roots of the degree-n polynomial c in [lo, hi] (finite, lo <= hi, c[n] != 0).
int solve_in_range(const double* c, int n, double lo, double hi, double* roots) {
  if (n == 1) {
    double x = -c[0] / c[1];
    if (x >= lo && x <= hi) {
      roots[0] = x;
      return 1;
    }
    return 0;
  }
  // Critical points: the roots of the derivative split [lo, hi] into pieces on
  // which p is monotone.
  double d[kMaxPolynomialDegree];
  for (int i = 0; i < n; ++i) d[i] = (i + 1) * c[i + 1];
  double points[kMaxPolynomialDegree + 2];
  int np = 0;
  points[np++] = lo;
  np += solve_in_range(d, n - 1, lo, hi, points + 1);
  points[np++] = hi;

  // Values at the piece ends; those within rounding of zero are exact zeros,
  // so a tangency (an extremum touching zero) becomes one root, not two or none.
  double values[kMaxPolynomialDegree + 2];
  for (int k = 0; k < np; ++k) {
    double v = evaluate_polynomial(c, n, points[k]);
    values[k] = std::abs(v) <= polynomial_rounding_bound(c, n, points[k]) ? 0.0 : v;
  }

  int count = 0;
  auto add = [&](double x) {
    if (count < n && (count == 0 || x > roots[count - 1])) roots[count++] = x;
  };
  for (int k = 0; k < np; ++k) {
    if (values[k] == 0.0) add(points[k]);
    if (k + 1 < np && points[k] < points[k + 1] && opposite_signs(values[k], values[k + 1])) {
      // Start from the parabola at the critical end (the one with the smaller
      // value when both are): points[1 .. np - 2] are critical points.
      bool a_critical = k >= 1, b_critical = k + 1 <= np - 2;
      if (a_critical && b_critical) {
        if (std::abs(values[k]) <= std::abs(values[k + 1])) {
          b_critical = false;
        } else {
          a_critical = false;
        }
      }
      double start = kNaN;
      if (a_critical) start = start_from_critical_point(c, n, points[k], values[k], 1.0);
      if (b_critical) start = start_from_critical_point(c, n, points[k + 1], values[k + 1], -1.0);
      add(refine_root(c, n, points[k], points[k + 1], values[k], values[k + 1], start));
    }
  }
  return count;
}

// A bound on the magnitude of every complex root (Fujiwara's bound, slightly
// widened against rounding), computed through logarithms so it cannot overflow.
double root_bound(const double* c, int n) {
  double log_lead = std::log2(std::abs(c[n]));
  bool any = false;
  double best = 0.0;
  for (int k = 1; k <= n; ++k) {
    if (c[n - k] == 0.0) continue;
    double candidate = (std::log2(std::abs(c[n - k])) - log_lead) / k;
    best = any ? std::max(best, candidate) : candidate;
    any = true;
  }
  if (!any) return 0.0;  // p = c[n] x^n: the only root is 0
  return 2.0 * std::exp2(best) * (1.0 + 1e-6) + std::numeric_limits<double>::min();
}

}  // namespace

double evaluate_polynomial(const double* c, int degree, double x) {
  double f = c[degree];
  for (int i = degree - 1; i >= 0; --i) f = f * x + c[i];
  return f;
}

double polynomial_rounding_bound(const double* c, int degree, double x) {
  double ax = std::abs(x);
  double sum = std::abs(c[degree]);
  for (int i = degree - 1; i >= 0; --i) sum = sum * ax + std::abs(c[i]);
  return rounding_bound(degree, sum);
}

int solve_polynomial(const double* c_in, int degree, double lo, double hi, double* roots) {
  if (degree < 0 || degree > kMaxPolynomialDegree || !(lo <= hi)) return 0;
  double c[kMaxPolynomialDegree + 1];
  double largest = 0.0;
  for (int i = 0; i <= degree; ++i) {
    if (!std::isfinite(c_in[i])) return 0;
    c[i] = c_in[i];
    largest = std::max(largest, std::abs(c[i]));
  }
  while (degree > 0 && c[degree] == 0.0) --degree;
  if (degree == 0) return 0;
  // Scale by a power of two (exactly) so the largest coefficient is near 1:
  // keeps Horner's rule clear of overflow and underflow for extreme inputs.
  int exponent;
  std::frexp(largest, &exponent);
  for (int i = 0; i <= degree; ++i) c[i] = std::ldexp(c[i], -exponent);

  double bound = root_bound(c, degree);
  lo = std::max(lo, -bound);
  hi = std::min(hi, bound);
  if (!(lo <= hi)) return 0;
  return solve_in_range(c, degree, lo, hi, roots);
}

}  // namespace lucent
