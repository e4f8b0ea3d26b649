// pow_fast(x, e): std::pow(x, e), by repeated squaring when e is a small
// integer and by square roots when it is 1/2 or 1/4. The Whitted lighting
// raises cosines to POV-Ray's phong_size, specular exponent, brilliance, spotlight tightness and fade_power per light
// per hit; those are whole numbers in most scenes (phong_size 40, tightness
// 10, fade_power 2), and libm's pow was a fifth of the render time of a
// typical sample scene (lights/spotlite.pov under perf); a superellipsoid's
// implicit function takes four powers per evaluation, with exponents 2/e and
// e/2 that are whole numbers or halves for the usual e = 1, 0.5, 0.25, 2, 4.
// Squaring rounds once per multiplication, and each squaring doubles the
// relative error it carries: the result is within about |e| ulps of the true
// power (64 ulps, 1.4e-14, at most here) against pow's half ulp, far below an
// 8- or 16-bit pixel.
#pragma once

#include <cmath>

namespace lucent {

inline double pow_fast(double x, double e) {
  if (e >= -64.0 && e <= 64.0) {
    const int n = int(e);
    if (double(n) == e) {
      unsigned k = unsigned(n < 0 ? -n : n);
      double result = 1.0, base = x;
      while (k) {
        if (k & 1u) result *= base;
        base *= base;
        k >>= 1u;
      }
      return n < 0 ? 1.0 / result : result;
    }
  }
  // Square roots, for x >= 0 (sqrt is correctly rounded; pow(-0, 0.5) is +0).
  if (x >= 0.0) {
    if (e == 0.5) return std::sqrt(x) + 0.0;
    if (e == 0.25) return std::sqrt(std::sqrt(x)) + 0.0;
  }
  return std::pow(x, e);
}

}  // namespace lucent
