// Randomised property tests for every analytic primitive: for random rays with
// random direction lengths, every crossing lies on the surface (checked with
// implicit functions written here independently), its normal is unit and
// outward (entering iff n.d < 0), inside() flips across it, crossings come in
// increasing t within (tmin, tmax), and for closed solids inside() along the
// ray agrees with the parity of the crossings before each point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/geometry/box.h"
#include "core/geometry/cone.h"
#include "core/geometry/cylinder.h"
#include "core/geometry/disc.h"
#include "core/geometry/plane.h"
#include "core/geometry/sphere.h"

namespace lucent {
namespace {

// Distance-like error of a reported crossing point from the face it names.
using SurfaceError = std::function<double(const Vec3&, int face)>;

struct Case {
  std::string name;
  std::shared_ptr<Shape> shape;
  SurfaceError error;
  bool closed;  // inside() changes only across reported crossings
  Bounds aim;   // where the random rays are aimed
};

double excess(double v, double lo, double hi) {
  return std::max({0.0, lo - v, v - hi});
}

// Axial coordinate and distance from the axis of p for the segment a -> b.
void axial(const Vec3& a, const Vec3& b, const Vec3& p, double& z, double& rho, double& len) {
  Vec3 w = b - a;
  len = glm::length(w);
  w /= len;
  z = glm::dot(p - a, w);
  rho = glm::length((p - a) - z * w);
}

SurfaceError cone_error(Vec3 a, double ra, Vec3 b, double rb) {
  return [=](const Vec3& p, int face) {
    double z, rho, len;
    axial(a, b, p, z, rho, len);
    double k = (rb - ra) / len;
    if (face == 1) return std::abs(z) + excess(rho, 0.0, ra);
    if (face == 2) return std::abs(z - len) + excess(rho, 0.0, rb);
    return std::abs(rho - (ra + k * z)) / std::sqrt(1.0 + k * k) + excess(z, 0.0, len);
  };
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  Vec3 sc(0.5, -0.3, 0.2);
  cases.push_back({"sphere", std::make_shared<Sphere>(sc, 1.7),
                   [=](const Vec3& p, int) { return std::abs(glm::length(p - sc) - 1.7); }, true,
                   Bounds{sc - Vec3(1.7), sc + Vec3(1.7)}});
  Vec3 pn = glm::normalize(Vec3(0.3, 1.0, -0.4));
  cases.push_back({"plane", std::make_shared<Plane>(pn, 0.6),
                   [=](const Vec3& p, int) { return std::abs(glm::dot(pn, p) - 0.6); }, true,
                   Bounds{Vec3(-3.0), Vec3(3.0)}});
  Vec3 lo(-1.0, -0.5, -2.0), hi(1.5, 0.8, 1.0);
  cases.push_back({"box", std::make_shared<Box>(hi, lo),
                   [=](const Vec3& p, int face) {
                     int axis = face / 2;
                     double e = std::abs(p[axis] - ((face & 1) ? hi[axis] : lo[axis]));
                     for (int k = 0; k < 3; ++k) {
                       if (k != axis) e += excess(p[k], lo[k], hi[k]);
                     }
                     return e;
                   },
                   true, Bounds{lo, hi}});
  Vec3 a(0.5, -1.5, 0.3), b(-0.7, 1.2, 1.1);
  for (bool open : {false, true}) {
    auto cyl = std::make_shared<Cylinder>(a, b, 0.9, open);
    cases.push_back({open ? "open cylinder" : "cylinder", cyl, cone_error(a, 0.9, b, 0.9), !open,
                     cyl->bounds()});
    auto cone = std::make_shared<Cone>(a, 1.3, b, 0.4, open);
    cases.push_back(
        {open ? "open cone" : "cone", cone, cone_error(a, 1.3, b, 0.4), !open, cone->bounds()});
  }
  auto pointed = std::make_shared<Cone>(b, 0.0, a, 1.1, false);
  cases.push_back({"pointed cone", pointed, cone_error(b, 0.0, a, 1.1), true, pointed->bounds()});
  Vec3 dc(0.2, 0.1, -0.4), dn = glm::normalize(Vec3(-0.5, 0.7, 1.0));
  auto disc = std::make_shared<Disc>(dc, dn, 1.6, 0.5);
  cases.push_back({"disc", disc,
                   [=](const Vec3& p, int) {
                     double h = glm::dot(p - dc, dn);
                     double r = glm::length((p - dc) - h * dn);
                     return std::abs(h) + excess(r, 0.5, 1.6);
                   },
                   false, disc->bounds()});
  return cases;
}

Vec3 uniform_in(std::mt19937_64& rng, const Bounds& b) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return b.lo + Vec3(u(rng), u(rng), u(rng)) * (b.hi - b.lo);
}

TEST(QuadricsRandom, CrossingsLieOnTheSurfaceAndFlipInside) {
  for (const Case& c : all_cases()) {
    SCOPED_TRACE(c.name);
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> log_scale(std::log(0.01), std::log(100.0));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Bounds world{Vec3(-6.0), Vec3(6.0)};
    int rays_hit = 0, flips_checked = 0, walks_checked = 0;
    const int kRays = 20000;
    for (int i = 0; i < kRays; ++i) {
      Vec3 o = uniform_in(rng, world);
      double scale = std::exp(log_scale(rng));
      Vec3 d = (uniform_in(rng, c.aim) - o) * scale;  // reaches the aim point at t = 1 / scale
      double tmax = 2.0 / scale;
      double tmin = unit(rng) < 0.5 ? 0.0 : -tmax;
      LocalCrossings hits;
      c.shape->intersect_all(Ray{o, d}, tmin, tmax, hits);
      if (!hits.empty()) ++rays_hit;
      double dlen = glm::length(d);
      for (size_t k = 0; k < hits.size(); ++k) {
        const LocalCrossing& x = hits[k];
        ASSERT_GT(x.t, tmin);
        ASSERT_LT(x.t, tmax);
        if (k > 0) {
          ASSERT_GE(x.t, hits[k - 1].t);
        }
        Vec3 p = o + x.t * d;
        ASSERT_LT(c.error(p, x.face), 1e-9) << "t=" << x.t << " face=" << x.face;
        Vec3 n = c.shape->normal(p, x);
        ASSERT_NEAR(glm::length(n), 1.0, 1e-12);
        // Step 1e-6 off the surface either way along the ray, unless the ray
        // grazes or another crossing is that close.
        double cosine = glm::dot(n, d) / dlen;
        if (std::abs(cosine) < 1e-3) continue;
        double step = 1e-6 / std::abs(glm::dot(n, d));
        bool crowded = (k > 0 && x.t - hits[k - 1].t < 3.0 * step) ||
                       (k + 1 < hits.size() && hits[k + 1].t - x.t < 3.0 * step);
        if (crowded) continue;
        bool before = c.shape->inside(o + (x.t - step) * d);
        bool after = c.shape->inside(o + (x.t + step) * d);
        ASSERT_NE(before, after) << "t=" << x.t << " face=" << x.face;
        ASSERT_EQ(after, cosine < 0.0) << "normal not outward, face=" << x.face;
        ++flips_checked;
      }
      if (!c.closed) continue;
      // Walk the segment: inside() at each sample must match the inside state
      // at tmin toggled once per crossing passed, which catches missed pairs.
      bool start = c.shape->inside(o + tmin * d);
      size_t passed = 0;
      for (int j = 1; j < 64; ++j) {
        double s = tmin + (tmax - tmin) * j / 64.0;
        while (passed < hits.size() && hits[passed].t < s) ++passed;
        bool near = false;
        for (const LocalCrossing& x : hits) near = near || std::abs(x.t - s) * dlen < 1e-7;
        if (near) continue;
        ASSERT_EQ(c.shape->inside(o + s * d), start != (passed % 2 == 1)) << "sample " << j;
        ++walks_checked;
      }
    }
    EXPECT_GT(rays_hit, kRays / 4);
    EXPECT_GT(flips_checked, kRays / 4);
    if (c.closed) {
      EXPECT_GT(walks_checked, 60 * kRays);
    }
  }
}

TEST(QuadricsRandom, OffsetAlongTheRayShiftsTByTheSameAmount) {
  // Moving the origin along the ray by s d must shift every t by exactly -s
  // (up to rounding): the same line, reparameterised.
  for (const Case& c : all_cases()) {
    SCOPED_TRACE(c.name);
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> shift(-3.0, 3.0);
    const Bounds world{Vec3(-6.0), Vec3(6.0)};
    int compared = 0, undecided = 0;
    for (int i = 0; i < 3000; ++i) {
      Vec3 o = uniform_in(rng, world);
      Vec3 d = uniform_in(rng, c.aim) - o;
      double s = shift(rng);
      LocalCrossings a, b;
      c.shape->intersect_all(Ray{o, d}, -kInfinity, kInfinity, a);
      c.shape->intersect_all(Ray{o + s * d, d}, -kInfinity, kInfinity, b);
      if (a.size() != b.size()) {  // a rim or tangent case decided differently: rare
        ++undecided;
        continue;
      }
      for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_NEAR(a[k].t - s, b[k].t, 1e-9);
        EXPECT_EQ(a[k].face, b[k].face);
        ++compared;
      }
    }
    EXPECT_GT(compared, 1000);
    EXPECT_LE(undecided, 2);
  }
}

}  // namespace
}  // namespace lucent
