// Real roots of polynomials up to degree 6 inside an interval, in double
// precision. Used by the torus (a quartic) and by any other algebraic shape.
//
// Method: the real roots of the derivative split the interval into pieces on
// which the polynomial is monotone; each piece whose ends have opposite signs
// holds exactly one root, found by Newton's method (started from the Taylor
// parabola at the piece's critical end) kept inside a shrinking bracket
// (bisection when Newton misbehaves) to full double precision. A
// critical point where the polynomial's value is within its own rounding error
// of zero is reported as one (multiple) root: a tangent ray gives one root at
// its double root, never two nearly equal ones or none.
#pragma once

namespace lucent {

// The highest degree solve_polynomial accepts (6: a lathe of cubic splines).
constexpr int kMaxPolynomialDegree = 6;

// p(x) = c[0] + c[1] x + ... + c[degree] x^degree, by Horner's rule.
double evaluate_polynomial(const double* c, int degree, double x);

// A bound on the rounding error of evaluate_polynomial at x: a small multiple
// of eps * sum |c[i]| |x|^i. Values below it carry no sign information.
double polynomial_rounding_bound(const double* c, int degree, double x);

// Appends to `roots` the distinct real roots of p with lo <= x <= hi, in
// increasing order, and returns how many it wrote (at most `degree`; `roots`
// must have room for that many). Coefficients are in increasing powers and
// leading zeros are allowed (the degree drops). lo and hi may be infinite: the
// search is limited to a bound that contains every root. A multiple root is
// reported once. Degree above kMaxPolynomialDegree, a constant polynomial, a
// non-finite coefficient or lo > hi gives 0.
int solve_polynomial(const double* c, int degree, double lo, double hi, double* roots);

}  // namespace lucent
