// High-precision references for the stability suite's grazing-ray and torus
// cases (issue 6): real roots of a polynomial in long double (80-bit, 64-bit
// mantissa: about 1000 times finer than double), isolated by the roots of its
// derivatives (between two consecutive critical points a polynomial is
// monotone, so each sign change holds exactly one root) and refined by
// bisection to the last bit. The inputs (ray origins and directions) are the
// same doubles Lucent gets, so the reference answers exactly the question
// Lucent answers, with 11 more bits.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace lucent::stability {

using Real = long double;

// c[0] + c[1] x + ... + c[n] x^n.
inline Real poly_eval(const Real* c, int n, Real x) {
  Real f = c[n];
  for (int i = n - 1; i >= 0; --i) f = f * x + c[i];
  return f;
}

// The one root in [a, b] of a polynomial monotone there, with p(a), p(b) of
// opposite signs (or one of them 0), to the spacing of long doubles.
inline Real poly_bisect(const Real* c, int n, Real a, Real b) {
  Real fa = poly_eval(c, n, a);
  for (int i = 0; i < 200; ++i) {
    Real m = a + (b - a) / 2;
    if (!(m > a && m < b)) break;
    Real fm = poly_eval(c, n, m);
    if (fm == 0) return m;
    if ((fm < 0) == (fa < 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return a + (b - a) / 2;
}

// Distinct real roots in [lo, hi], increasing; `critical` receives the
// critical points (roots of p') in (lo, hi), where a double root shows as a
// value near zero without a sign change.
inline std::vector<Real> poly_roots(const Real* c, int n, Real lo, Real hi,
                                    std::vector<Real>* critical = nullptr) {
  std::vector<Real> roots;
  while (n > 0 && c[n] == 0) --n;
  if (n == 0) return roots;
  if (n == 1) {
    Real x = -c[0] / c[1];
    if (x >= lo && x <= hi) roots.push_back(x);
    return roots;
  }
  Real d[16];
  for (int i = 1; i <= n; ++i) d[i - 1] = Real(i) * c[i];
  std::vector<Real> crit = poly_roots(d, n - 1, lo, hi);
  if (critical) *critical = crit;
  std::vector<Real> knots;
  knots.push_back(lo);
  for (Real x : crit)
    if (x > lo && x < hi) knots.push_back(x);
  knots.push_back(hi);
  for (size_t i = 0; i + 1 < knots.size(); ++i) {
    Real fa = poly_eval(c, n, knots[i]), fb = poly_eval(c, n, knots[i + 1]);
    if (fa == 0) {
      if (roots.empty() || roots.back() != knots[i]) roots.push_back(knots[i]);
      continue;
    }
    if (fb == 0 || (fa < 0) != (fb < 0)) roots.push_back(poly_bisect(c, n, knots[i], knots[i + 1]));
  }
  return roots;
}

// The signed distance of p from a torus (major R around y, minor r):
// negative inside. 1-Lipschitz, so |g| is how far a point is from the surface.
inline Real torus_distance(Real x, Real y, Real z, Real major, Real minor) {
  Real rho = std::sqrt(x * x + z * z);
  return std::hypot(rho - major, y) - minor;
}

// The torus quartic of the ray o + t d (doubles, taken exactly), in long
// double: its real crossings t (increasing) and the tangency margin, the
// smallest |distance| / minor at a critical point of the quartic that lies
// within 1e-2 minor of the surface (a ray that nearly touches it there), or
// infinity when there is none. Rays with a small margin are tangent within
// rounding: whether they touch is a coin toss for any double solver.
struct TorusReference {
  std::vector<Real> t;
  Real margin = INFINITY;
};

inline TorusReference torus_reference(const double o[3], const double d[3], double major_d,
                                      double minor_d) {
  Real ox = o[0], oy = o[1], oz = o[2], dx = d[0], dy = d[1], dz = d[2];
  Real major = major_d, minor = minor_d;
  Real a = dx * dx + dy * dy + dz * dz;
  Real tm = -(ox * dx + oy * dy + oz * dz) / a;  // closest approach to the centre
  Real px = ox + tm * dx, py = oy + tm * dy, pz = oz + tm * dz;
  Real p2 = px * px + py * py + pz * pz;
  Real outer = (major + minor) * Real(1.001);
  TorusReference ref;
  if (p2 >= outer * outer) return ref;
  Real half = std::sqrt((outer * outer - p2) / a);
  Real b = px * dx + py * dy + pz * dz;
  Real k = p2 + major * major - minor * minor;
  Real exx = dx * dx + dz * dz, fxx = px * dx + pz * dz, gxx = px * px + pz * pz;
  Real c[5];
  c[4] = a * a;
  c[3] = 4 * a * b;
  c[2] = 4 * b * b + 2 * a * k - 4 * major * major * exx;
  c[1] = 4 * b * k - 8 * major * major * fxx;
  c[0] = k * k - 4 * major * major * gxx;
  std::vector<Real> crit;
  for (Real s : poly_roots(c, 4, -half, half, &crit)) ref.t.push_back(tm + s);
  for (Real s : crit) {
    Real g = torus_distance(px + s * dx, py + s * dy, pz + s * dz, major, minor);
    if (std::fabs(g) < Real(1e-2) * minor) ref.margin = std::min(ref.margin, std::fabs(g) / minor);
  }
  return ref;
}

// __float128 (113-bit mantissa) for the sphere reference, where long double
// is not enough: origin - center for an eye 1e-2 above a ground sphere of
// radius 1e7 needs 1e-12 of 1e7 just to hold the eye's height to 1e-10.
using Quad = __float128;

// sqrt in quad precision: one Newton step from the long double root (64 bits
// correct) doubles the correct bits, without libquadmath.
inline Quad quad_sqrt(Quad x) {
  if (!(x > 0)) return 0;
  Quad y = Quad(std::sqrt(static_cast<long double>(x)));
  return (y + x / y) / 2;
}

// The nearest t > 0 at which o + t d meets the sphere (c, r) (NaN: none), in
// quad precision on the doubles as given, and the ray's tangency margin
// | |offset of the closest point from c| - r | / r.
inline Real sphere_reference(const double o[3], const double d[3], const double c[3], double r, Real& margin) {
  Quad w[3], dd[3];
  for (int i = 0; i < 3; ++i) {
    w[i] = Quad(o[i]) - Quad(c[i]);
    dd[i] = d[i];
  }
  Quad a = dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2];
  Quad h = (w[0] * dd[0] + w[1] * dd[1] + w[2] * dd[2]) / a, p2 = 0;
  for (int i = 0; i < 3; ++i) p2 += (w[i] - h * dd[i]) * (w[i] - h * dd[i]);
  Quad rr = r, dist = quad_sqrt(p2);
  margin = Real((dist > rr ? dist - rr : rr - dist) / rr);
  if (p2 > rr * rr) return NAN;
  Quad half = quad_sqrt((rr * rr - p2) / a);
  if (-h - half > 0) return Real(-h - half);
  if (-h + half > 0) return Real(-h + half);
  return NAN;
}

}  // namespace lucent::stability
