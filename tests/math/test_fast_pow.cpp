// pow_fast against std::pow: whole exponents by squaring within |e| + 2 ulps
// (negative bases and exponents included), square roots for 1/2 and 1/4,
// and every other exponent (and the special values) exactly as std::pow.
#include "core/math/fast_pow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace lucent {
namespace {

TEST(FastPow, WholeExponentsMatchPowWithinAFewUlps) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> base(-3.0, 3.0);
  for (int e = -64; e <= 64; ++e) {
    for (int k = 0; k < 200; ++k) {
      double x = base(rng);
      double want = std::pow(x, double(e)), got = pow_fast(x, double(e));
      if (std::isinf(want) || want == 0.0) {
        EXPECT_EQ(got, want) << x << "^" << e;
        continue;
      }
      // Within |e| + 2 ulps (each squaring doubles the relative error).
      const double ulps = std::abs(e) + 2.0;
      EXPECT_NEAR(got, want, ulps * std::numeric_limits<double>::epsilon() * std::abs(want))
          << x << "^" << e;
    }
  }
  EXPECT_EQ(pow_fast(-2.0, 3.0), -8.0);
  EXPECT_EQ(pow_fast(0.0, 0.0), 1.0);
  EXPECT_EQ(pow_fast(5.0, 0.0), 1.0);
}

TEST(FastPow, RootsAndOtherExponentsAreStdPow) {
  for (double x : {0.0, 1e-300, 0.3, 1.0, 2.0, 1e300, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(pow_fast(x, 0.5), std::pow(x, 0.5)) << x;
    if (std::isinf(x)) EXPECT_EQ(pow_fast(x, 0.25), std::pow(x, 0.25));
    else EXPECT_NEAR(pow_fast(x, 0.25), std::pow(x, 0.25), 4e-16 * std::pow(x, 0.25)) << x;
    EXPECT_EQ(pow_fast(x, 0.4), std::pow(x, 0.4)) << x;
    EXPECT_EQ(pow_fast(x, 65.0), std::pow(x, 65.0)) << x;
  }
  EXPECT_EQ(std::signbit(pow_fast(-0.0, 0.5)), std::signbit(std::pow(-0.0, 0.5)));
  EXPECT_TRUE(std::isnan(pow_fast(-1.0, 0.5)));
  EXPECT_TRUE(std::isnan(pow_fast(std::nan(""), 2.0)));
}

}  // namespace
}  // namespace lucent
