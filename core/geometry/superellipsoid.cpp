// Superellipsoid: piecewise sampling and root refinement along the ray, the
// inside test and the normal; see superellipsoid.h.
#include "core/geometry/superellipsoid.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/geometry/shape_checks.h"
#include "core/math/fast_pow.h"
#include "core/mesh/mesh_builders.h"

namespace lucent {

namespace {

constexpr double kBox = 1.01;  // POV-Ray's MIN_VALUE / MAX_VALUE
constexpr double kZeroTolerance = 1e-10;
constexpr int kSamplesPerPiece = 6;  // catches a piece entered and left again

// (x^e + y^e)^(1/e) for x, y >= 0, written to avoid overflow (POV-Ray's evaluate_g).
double combine(double x, double y, double e) {
  if (x > y) {
    double g = 1.0 + pow_fast(y / x, e);
    if (g != 1.0) g = pow_fast(g, 1.0 / e);
    return g * x;
  }
  if (y != 0.0) {
    double g = 1.0 + pow_fast(x / y, e);
    if (g != 1.0) g = pow_fast(g, 1.0 / e);
    return g * y;
  }
  return 0.0;
}

}  // namespace

Superellipsoid::Superellipsoid(double e, double n) {
  require_exponents(e, n);
  ex_ = 2.0 / e;
  ez_ = 2.0 / n;
}

double Superellipsoid::evaluate(const Vec3& p) const {
  return combine(combine(std::abs(p.x), std::abs(p.y), ex_), std::abs(p.z), ez_) - 1.0;
}

void Superellipsoid::intersect_all(const Ray& ray, double tmin, double tmax,
                                   LocalCrossings& out) const {
  double len = glm::length(ray.direction);
  if (!(len > 0.0) || !std::isfinite(len)) return;
  const Vec3 o = ray.origin;
  const Vec3 d = ray.direction / len;
  // Clip to the box and to the caller's range (in unit-direction length).
  double s0 = tmin * len, s1 = tmax * len;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (std::abs(o[a]) > kBox) return;
      continue;
    }
    double n = (-kBox - o[a]) / d[a], f = (kBox - o[a]) / d[a];
    if (n > f) std::swap(n, f);
    s0 = std::max(s0, n);
    s1 = std::min(s1, f);
  }
  if (!(s0 < s1)) return;

  // Break points: the cutting planes.
  double cuts[16];  // at most 11 (s0, 9 planes, s1); room to spare keeps -Warray-bounds quiet
  int nc = 0;
  cuts[nc++] = s0;
  auto plane = [&](double a, double b, double c) {  // a x + b y + c z = 0
    double den = a * d.x + b * d.y + c * d.z;
    if (den == 0.0) return;
    double s = -(a * o.x + b * o.y + c * o.z) / den;
    if (s > s0 && s < s1) cuts[nc++] = s;
  };
  plane(1, 1, 0), plane(1, -1, 0), plane(1, 0, 1), plane(1, 0, -1), plane(0, 1, 1);
  plane(0, 1, -1), plane(1, 0, 0), plane(0, 1, 0), plane(0, 0, 1);
  cuts[nc++] = s1;
  std::sort(cuts, cuts + nc);

  auto f = [&](double s) { return evaluate(o + s * d); };
  auto push = [&](double s) {
    double t = s / len;
    if (!(t > tmin && t < tmax)) return;
    if (!out.empty() && out.back().t == t) return;
    out.push_back({t, 0, 0.0, 0.0});
  };
  // Refines a sign change between a and b (fa, fb of opposite signs) by
  // bisection mixed with regula falsi (Illinois), to the spacing of doubles.
  auto refine = [&](double a, double b, double fa, double fb) {
    int side = 0;
    for (int iter = 0; iter < 200; ++iter) {
      double x = (a * fb - b * fa) / (fb - fa);
      if (!(x > a && x < b)) x = 0.5 * (a + b);
      if (iter % 4 == 3) x = 0.5 * (a + b);  // guaranteed shrinkage
      double fx = f(x);
      if (fx == 0.0) return x;
      if ((fx < 0.0) == (fa < 0.0)) {
        a = x;
        fa = fx;
        if (side == -1) fb *= 0.5;
        side = -1;
      } else {
        b = x;
        fb = fx;
        if (side == 1) fa *= 0.5;
        side = 1;
      }
      if (b - a <=
          4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b)))
        break;
    }
    return 0.5 * (a + b);
  };

  double prev_s = cuts[0], prev_f = f(prev_s);
  if (std::abs(prev_f) < kZeroTolerance && prev_s > s0) push(prev_s);
  for (int i = 1; i < nc; ++i) {
    double a = cuts[i - 1], b = cuts[i];
    if (!(b > a)) continue;
    for (int k = 1; k <= kSamplesPerPiece; ++k) {
      double s = k == kSamplesPerPiece ? b : a + (b - a) * double(k) / kSamplesPerPiece;
      double fs = f(s);
      if (fs == 0.0) {
        push(s);
      } else if (prev_f != 0.0 && (fs < 0.0) != (prev_f < 0.0)) {
        push(refine(prev_s, s, prev_f, fs));
      }
      prev_s = s;
      prev_f = fs;
    }
  }
}

bool Superellipsoid::inside(const Vec3& p) const {
  return evaluate(p) < 1e-10;
}

Vec3 Superellipsoid::normal(const Vec3& p, const LocalCrossing& /*c*/) const {
  Vec3 n = p;
  double z2n = 0.0, r = 0.0;
  if (p.z != 0.0) {
    z2n = std::pow(std::abs(p.z), ez_);
    n.z = z2n / p.z;
  }
  if (std::abs(p.x) > std::abs(p.y)) {
    r = std::pow(std::abs(p.y / p.x), ex_);
    n.x = (1.0 - z2n) / p.x;
    n.y = p.y != 0.0 ? (1.0 - z2n) * r / p.y : 0.0;
  } else if (p.y != 0.0) {
    r = std::pow(std::abs(p.x / p.y), ex_);
    n.x = p.x != 0.0 ? (1.0 - z2n) * r / p.x : 0.0;
    n.y = (1.0 - z2n) / p.y;
  }
  if (n.z != 0.0) n.z *= 1.0 + r;
  double l = glm::length(n);
  return l > 0.0 && std::isfinite(l) ? n / l : Vec3(0.0, 1.0, 0.0);
}

Bounds Superellipsoid::bounds() const {
  return {Vec3(-1.0), Vec3(1.0)};
}

void check(const SuperellipsoidDesc& d) { require_exponents(d.e, d.n); }

std::unique_ptr<Shape> make_shape(const SuperellipsoidDesc& d) { return std::make_unique<Superellipsoid>(d.e, d.n); }

bool tessellate(const SuperellipsoidDesc& s, const TessellateOptions& o, TriMesh& m, std::string& /*note*/) {
  check(s);
  int segs = circle_segments(o.detail);
  auto spow = [](double c, double p) { return std::copysign(std::pow(std::abs(c), p), c); };
  int rows = std::max(4, segs / 2) + 1;
  TriMesh part;
  auto f = [&](int i, int j) {
    double u = 2.0 * kPi * double(i) / double(segs);
    double v = -0.5 * kPi + kPi * double(j) / double(rows - 1);
    if (j == 0) return Vec3(0.0, 0.0, -1.0);
    if (j == rows - 1) return Vec3(0.0, 0.0, 1.0);
    double cv = spow(std::cos(v), s.n);
    return Vec3(cv * spow(std::cos(u), s.e), cv * spow(std::sin(u), s.e), spow(std::sin(v), s.n));
  };
  add_surface(part, segs, rows, false, f, [&](int j) { return j == 0 || j == rows - 1; });
  orient_outward(part);
  m.append(std::move(part));
  return true;
}

int crossing_bound(const SuperellipsoidDesc&) { return kUnknownCrossings; }

}  // namespace lucent
