// Stability suite, polynomial solvers (issue 6, "where methods fail"): the
// torus quartic (core/geometry/torus.cpp) at grazing angles, against a long
// double reference (tests/stability/high_precision.h) on the same double
// rays. Over 10^5 rays on five tori (thin, fat, and at scales 1e-4 and 1e4):
// rays tangent to the tube at random points (offset 0 and +-1e-12 .. 1e-3 of
// the minor radius along the normal), vertical rays tangent to the inner and
// outer equators, rays along the axis through the hole, and random rays.
// Figures: wrong root counts on rays that are not tangent within rounding,
// the largest relative root error there, and the largest distance of any
// reported hit from the true surface (no false hits at all).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/geometry/torus.h"
#include "tests/stability/high_precision.h"
#include "tests/stability/stability_support.h"

namespace lucent {
namespace {

using stability::Real;

// Rays whose tangency margin (see TorusReference) is below this fraction of
// the minor radius count as tangent within rounding: one crossing, two or
// none are all right there. Measured: Lucent decides every ray at offsets
// down to 1e-10 of the minor radius; at 1e-12 (2e-14 of the torus' size for
// the thin one, a hundred doubles' spacing) 42 of 1600 rays on the thin torus
// get a wrong count, none on the others.
constexpr double kTangentMargin = 1e-11;

struct Tally {
  long rays = 0, decided = 0, tangent = 0;
  long wrong_counts = 0;        // decided rays whose crossing count differs
  double max_rel_error = 0.0;   // |t - t_ref| / t_ref on decided rays
  double max_backward = 0.0;    // |distance to surface| / minor at any reported hit
  std::string worst;
};

void check_ray(const Torus& torus, const Vec3& o, const Vec3& d, Tally& tally) {
  LocalCrossings hits;
  torus.intersect_all(Ray{o, d}, 0.0, kInfinity, hits);
  const double od[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z};
  stability::TorusReference ref = stability::torus_reference(od, dd, torus.major(), torus.minor());
  std::vector<Real> want;
  for (Real t : ref.t)
    if (t > 0) want.push_back(t);
  ++tally.rays;
  for (const LocalCrossing& h : hits) {
    Real x = Real(o.x) + Real(h.t) * Real(d.x), y = Real(o.y) + Real(h.t) * Real(d.y),
         z = Real(o.z) + Real(h.t) * Real(d.z);
    double g = double(std::fabs(stability::torus_distance(x, y, z, torus.major(), torus.minor())) /
                      Real(torus.minor()));
    tally.max_backward = std::max(tally.max_backward, g);
  }
  if (ref.margin < kTangentMargin) {
    ++tally.tangent;
    return;
  }
  ++tally.decided;
  if (hits.size() != want.size()) {
    if (tally.wrong_counts++ < 3)
      std::printf("  wrong count: R %g r %g o (%.17g %.17g %.17g) d (%.17g %.17g %.17g): %zu not %zu "
                  "(margin %.3Lg)\n",
                  torus.major(), torus.minor(), o.x, o.y, o.z, d.x, d.y, d.z, hits.size(), want.size(),
                  ref.margin);
    return;
  }
  for (size_t i = 0; i < want.size(); ++i) {
    double rel = double(std::fabs(Real(hits[i].t) - want[i]) / want[i]);
    if (rel > tally.max_rel_error) tally.max_rel_error = rel;
  }
}

// A unit vector perpendicular to n.
Vec3 perpendicular(const Vec3& n, double angle) {
  Vec3 a = std::fabs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  Vec3 u = glm::normalize(glm::cross(n, a)), v = glm::cross(n, u);
  return std::cos(angle) * u + std::sin(angle) * v;
}

void shoot_torus(double major, double minor, std::mt19937_64& rng, Tally& tally) {
  Torus torus(major, minor);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double far = 3.0 * (major + minor);
  const double offsets[] = {0.0, 1e-12, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3};
  // Tangent to the tube at a random point, in a random tangent direction.
  for (int i = 0; i < 1200; ++i) {
    double phi = 2 * kPi * unit(rng), theta = 2 * kPi * unit(rng), angle = 2 * kPi * unit(rng);
    Vec3 radial(std::cos(phi), 0, std::sin(phi));
    Vec3 n = std::cos(theta) * radial + Vec3(0, std::sin(theta), 0);
    Vec3 p = major * radial + minor * n;
    Vec3 dir = perpendicular(n, angle);
    for (double off : offsets)
      for (double sign : {1.0, -1.0}) {
        if (off == 0.0 && sign < 0) continue;
        Vec3 q = p + sign * off * minor * n;
        check_ray(torus, q - far * dir, dir, tally);
      }
  }
  // Vertical rays tangent to the inner (rho = R - r) and outer (rho = R + r)
  // equators, from above and below.
  for (int i = 0; i < 200; ++i) {
    double phi = 2 * kPi * unit(rng);
    Vec3 radial(std::cos(phi), 0, std::sin(phi));
    for (double rho : {major - minor, major + minor})
      for (double off : offsets)
        for (double sign : {1.0, -1.0}) {
          if (off == 0.0 && sign < 0) continue;
          Vec3 q = (rho + sign * off * minor) * radial;
          double up = (i % 2) ? 1.0 : -1.0;
          check_ray(torus, q - up * far * Vec3(0, 1, 0), up * Vec3(0, 1, 0), tally);
        }
  }
  // Along the axis through the hole, slightly off it and slightly tilted.
  for (int i = 0; i < 1000; ++i) {
    double s = std::pow(10.0, -12.0 + 9.0 * unit(rng)) * minor, a = 2 * kPi * unit(rng);
    Vec3 dir = glm::normalize(Vec3(s * std::cos(a), 1.0, s * std::sin(a)));
    Vec3 o = Vec3(s * std::sin(a), -far, s * std::cos(a));
    check_ray(torus, o, dir, tally);
  }
  // Random rays through the torus' bounds.
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 3000; ++i) {
    Vec3 from = glm::normalize(Vec3(gauss(rng), gauss(rng), gauss(rng))) * far;
    Vec3 to((2 * unit(rng) - 1) * (major + minor), (2 * unit(rng) - 1) * minor,
            (2 * unit(rng) - 1) * (major + minor));
    check_ray(torus, from, glm::normalize(to - from), tally);
  }
}

TEST(StabilityTorus, QuarticRootsAtGrazingAnglesMatchTheHighPrecisionReference) {
  std::mt19937_64 rng(20261214);
  Tally all;
  const std::pair<double, double> tori[] = {{1.0, 0.25}, {1.0, 0.02}, {1.0, 0.8}, {1e4, 2.5e3}, {1e-4, 2.5e-5}};
  for (auto [major, minor] : tori) {
    Tally t;
    shoot_torus(major, minor, rng, t);
    std::printf("FIGURE torus R %g r %g: %ld rays (%ld tangent within rounding): %ld wrong counts, "
                "max relative root error %.3g, max hit distance from surface %.3g r\n",
                major, minor, t.rays, t.tangent, t.wrong_counts, t.max_rel_error, t.max_backward);
    all.rays += t.rays;
    all.decided += t.decided;
    all.tangent += t.tangent;
    all.wrong_counts += t.wrong_counts;
    all.max_rel_error = std::max(all.max_rel_error, t.max_rel_error);
    all.max_backward = std::max(all.max_backward, t.max_backward);
  }
  EXPECT_GE(all.rays, 100000);
  EXPECT_EQ(all.wrong_counts, 0);
  EXPECT_LT(all.max_rel_error, 2e-9);  // measured 5.1e-10 (thin torus, offset 1e-10)
  EXPECT_LT(all.max_backward, 1e-11);  // measured 1.0e-12
  stability::record_figure({"torus_quartic_root_counts", "polynomial solvers",
                            "Torus quartic: wrong crossing counts at grazing angles (5 tori)",
                            "wrong root counts", "rays", double(all.wrong_counts), std::nullopt, 0.0,
                            double(all.decided),
                            "rays tangent within 1e-11 of the minor radius are not counted (" +
                                std::to_string(all.tangent) + " of " + std::to_string(all.rays) +
                                "); reference: long double root isolation"});
  stability::record_figure({"torus_quartic_root_error", "polynomial solvers",
                            "Torus quartic: largest relative root error against long double",
                            "relative error", "", all.max_rel_error, std::nullopt, 2e-9, 0.0,
                            "on the rays that are not tangent within rounding"});
  stability::record_figure({"torus_quartic_hit_distance", "polynomial solvers",
                            "Torus quartic: largest distance of a reported hit from the surface",
                            "distance / minor radius", "", all.max_backward, std::nullopt, 1e-11, 0.0,
                            "all rays, tangent ones included: no false hits"});
}

}  // namespace
}  // namespace lucent
