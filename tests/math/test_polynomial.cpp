// Tests for solve_polynomial: known roots, multiple and clustered roots,
// extreme coefficient ranges, interval limits, and random polynomials built
// from known roots (checked against a condition-number-based tolerance).
#include "core/math/polynomial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace lucent {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Coefficients (increasing powers) of lead * prod (x - r).
std::vector<double> from_roots(const std::vector<double>& rs, double lead = 1.0) {
  std::vector<double> c{lead};
  for (double r : rs) {
    std::vector<double> next(c.size() + 1, 0.0);
    for (size_t i = 0; i < c.size(); ++i) {
      next[i + 1] += c[i];
      next[i] -= r * c[i];
    }
    c = next;
  }
  return c;
}

std::vector<double> solve(const std::vector<double>& c, double lo = -kInf, double hi = kInf) {
  double roots[kMaxPolynomialDegree];
  int n = solve_polynomial(c.data(), static_cast<int>(c.size()) - 1, lo, hi, roots);
  return std::vector<double>(roots, roots + n);
}

TEST(Polynomial, EvaluatesByHorner) {
  std::vector<double> c{1.0, -2.0, 0.0, 3.0};  // 1 - 2x + 3x^3
  EXPECT_DOUBLE_EQ(evaluate_polynomial(c.data(), 3, 2.0), 1.0 - 4.0 + 24.0);
  EXPECT_GT(polynomial_rounding_bound(c.data(), 3, 2.0), 0.0);
  EXPECT_LT(polynomial_rounding_bound(c.data(), 3, 2.0), 1e-12);
}

TEST(Polynomial, LinearAndQuadratic) {
  auto r = solve({-3.0, 2.0});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_DOUBLE_EQ(r[0], 1.5);
  r = solve({-6.0, -1.0, 1.0});  // (x - 3)(x + 2)
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], -2.0, 1e-15);
  EXPECT_NEAR(r[1], 3.0, 1e-15);
  EXPECT_TRUE(solve({1.0, 0.0, 1.0}).empty());  // x^2 + 1
}

TEST(Polynomial, QuarticWithFourKnownRootsInIncreasingOrder) {
  auto r = solve(from_roots({4.0, 1.0, 3.0, 2.0}), 0.0, 5.0);
  ASSERT_EQ(r.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r[i], i + 1.0, 1e-14);
}

TEST(Polynomial, IntervalLimitsAreHonouredAndInclusive) {
  auto c = from_roots({1.0, 2.0, 3.0, 4.0});
  auto r = solve(c, 1.5, 3.5);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], 2.0, 1e-14);
  EXPECT_NEAR(r[1], 3.0, 1e-14);
  r = solve(c, 2.0, 3.0);  // roots exactly on the ends count
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0], 2.0);
  EXPECT_EQ(r[1], 3.0);
  EXPECT_TRUE(solve(c, 4.5, 10.0).empty());
  EXPECT_TRUE(solve(c, 3.0, 2.0).empty());  // lo > hi
}

TEST(Polynomial, NoRealRoots) {
  EXPECT_TRUE(solve({1.0, 0.0, 0.0, 0.0, 1.0}).empty());  // x^4 + 1
  EXPECT_TRUE(solve({5.0, 0.0, 3.0, 0.0, 1.0}).empty());  // x^4 + 3x^2 + 5
  EXPECT_TRUE(solve({2.0, -2.0, 1.0}).empty());           // (x-1)^2 + 1
}

TEST(Polynomial, MultipleRootsAreReportedOnce) {
  auto r = solve(from_roots({2.0, 2.0, -1.0}));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], -1.0, 1e-14);
  EXPECT_NEAR(r[1], 2.0, 1e-7);
  r = solve(from_roots({1.0, 1.0, 3.0, 3.0}));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], 1.0, 1e-7);
  EXPECT_NEAR(r[1], 3.0, 1e-7);
  r = solve(from_roots({0.5, 0.5, 0.5}));  // triple root
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], 0.5, 1e-5);
  r = solve(from_roots({0.5, 0.5, 0.5, 0.5}));  // quadruple root
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], 0.5, 1e-3);
  r = solve({0.0, 0.0, 0.0, 0.0, 2.0});  // 2 x^4: root 0 only
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], 0.0);
}

TEST(Polynomial, TangencyIsOneRootAndNearTangencySplits) {
  // (x - 1)^2 + delta: a grazing ray. Within rounding: one root; clearly
  // below zero: two roots at 1 +- sqrt(-delta); clearly above: none.
  auto r = solve({1.0 + 1e-20, -2.0, 1.0});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], 1.0, 1e-12);
  r = solve({1.0 - 1e-6, -2.0, 1.0});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], 1.0 - 1e-3, 1e-12);
  EXPECT_NEAR(r[1], 1.0 + 1e-3, 1e-12);
  EXPECT_TRUE(solve({1.0 + 1e-6, -2.0, 1.0}).empty());
}

TEST(Polynomial, ClusteredRootsStaySeparate) {
  auto r = solve(from_roots({1.0, 1.001, 1.002, 1.003}));
  ASSERT_EQ(r.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r[i], 1.0 + 0.001 * i, 1e-6);
  r = solve(from_roots({1.0, 1.0 + 1e-6}));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], 1.0, 1e-9);
  EXPECT_NEAR(r[1], 1.0 + 1e-6, 1e-9);
}

TEST(Polynomial, WideRangeRootsKeepRelativeAccuracy) {
  std::vector<double> roots{-1e6, 1e-6, 1.0, 1e6};
  auto r = solve(from_roots(roots));
  ASSERT_EQ(r.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r[i], roots[i], 1e-12 * std::abs(roots[i]));
}

TEST(Polynomial, ExtremeCoefficientScalesDoNotMatter) {
  for (double scale : {1e-250, 1e-30, 1.0, 1e30, 1e250}) {
    auto r = solve(from_roots({-2.0, 0.25, 7.0}, scale));
    ASSERT_EQ(r.size(), 3u) << scale;
    EXPECT_NEAR(r[0], -2.0, 1e-13);
    EXPECT_NEAR(r[1], 0.25, 1e-13);
    EXPECT_NEAR(r[2], 7.0, 1e-13);
  }
}

TEST(Polynomial, LeadingZerosLowerTheDegree) {
  auto r = solve({-6.0, -1.0, 1.0, 0.0, 0.0});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], -2.0, 1e-15);
  EXPECT_NEAR(r[1], 3.0, 1e-15);
  EXPECT_TRUE(solve({3.0, 0.0, 0.0}).empty());  // a nonzero constant
  EXPECT_TRUE(solve({0.0, 0.0}).empty());       // identically zero: no isolated roots
}

TEST(Polynomial, RejectsBadInput) {
  double roots[kMaxPolynomialDegree + 1];
  double c[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(solve_polynomial(c, 7, -10, 10, roots), 0);  // degree above 6
  double nan_c[3] = {1.0, std::nan(""), 1.0};
  EXPECT_EQ(solve_polynomial(nan_c, 2, -10, 10, roots), 0);
  double lin[2] = {-1.0, 1.0};
  EXPECT_EQ(solve_polynomial(lin, 1, std::nan(""), 10, roots), 0);
}

// Random polynomials from known, well separated roots: every root is found,
// in order, within a few times its condition-number error bound.
TEST(Polynomial, RandomPolynomialsFromKnownRoots) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> root_dist(-10.0, 10.0);
  std::uniform_real_distribution<double> lead_dist(0.1, 10.0);
  int checked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    int degree = 1 + trial % 4;
    std::vector<double> rs;
    while (static_cast<int>(rs.size()) < degree) {
      double x = root_dist(rng);
      bool far =
          std::all_of(rs.begin(), rs.end(), [&](double y) { return std::abs(x - y) > 0.05; });
      if (far) rs.push_back(x);
    }
    std::sort(rs.begin(), rs.end());
    double lead = lead_dist(rng) * (trial % 3 == 0 ? -1.0 : 1.0);
    auto c = from_roots(rs, lead);
    auto found = solve(c, -20.0, 20.0);
    ASSERT_EQ(found.size(), rs.size()) << "trial " << trial;
    for (int i = 0; i < degree; ++i) {
      // |dr| ~ rounding of p near r / |p'(r)|.
      double dp = lead;
      for (int j = 0; j < degree; ++j)
        if (j != i) dp *= rs[i] - rs[j];
      double tol = 8.0 * polynomial_rounding_bound(c.data(), degree, rs[i]) / std::abs(dp) + 1e-15;
      EXPECT_NEAR(found[i], rs[i], tol) << "trial " << trial << " root " << i;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1000 * (1 + 2 + 3 + 4));
}

// The same, limited to a random sub-interval: exactly the roots inside it.
TEST(Polynomial, RandomPolynomialsInSubIntervals) {
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> root_dist(-5.0, 5.0);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> rs;
    for (int i = 0; i < 4; ++i) rs.push_back(root_dist(rng));
    std::sort(rs.begin(), rs.end());
    double lo = root_dist(rng), hi = lo + 3.0;
    // Keep roots clear of the ends and of each other so the answer is unambiguous.
    bool clear = true;
    for (int i = 0; i < 4; ++i) {
      clear = clear && std::abs(rs[i] - lo) > 1e-3 && std::abs(rs[i] - hi) > 1e-3;
      if (i > 0) clear = clear && rs[i] - rs[i - 1] > 1e-2;
    }
    if (!clear) continue;
    std::vector<double> expected;
    for (double r : rs)
      if (r > lo && r < hi) expected.push_back(r);
    auto found = solve(from_roots(rs), lo, hi);
    ASSERT_EQ(found.size(), expected.size()) << "trial " << trial;
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(found[i], expected[i], 1e-8);
  }

}

TEST(Polynomial, SexticWithSixRealRoots) {
  // (x+3)(x+2)(x+1)(x-0.5)(x-1.5)(x-4), expanded.
  const double r[6] = {-3, -2, -1, 0.5, 1.5, 4};
  double c[7] = {1, 0, 0, 0, 0, 0, 0};
  for (double root : r) {
    for (int i = 6; i >= 0; --i) c[i] = (i ? c[i - 1] : 0.0) - root * c[i];
  }
  double roots[kMaxPolynomialDegree];
  ASSERT_EQ(solve_polynomial(c, 6, -10, 10, roots), 6);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(roots[i], r[i], 1e-12);
  EXPECT_EQ(solve_polynomial(c, 6, 0.0, 1.0, roots), 1);
  EXPECT_NEAR(roots[0], 0.5, 1e-14);
}

}  // namespace
}  // namespace lucent
