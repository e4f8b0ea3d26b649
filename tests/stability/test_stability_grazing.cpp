// Stability suite, grazing and tangent rays (issue 6, "where methods fail"),
// through Lucent's own Scene (core/scene/scene.h: Embree user geometry over
// the analytic shapes): rays tangent or nearly tangent (offsets of 1e-12 ..
// 1e-3 of the radius, inside and outside) to a unit sphere, to a small sphere
// (r 1e-3) 1e6 away, to a huge sphere (r 1e7) used as the ground and seen at
// grazing angles from 1e-2 .. 1e2 above it, and to the tube of a torus. Each
// ray's hit or miss and nearest distance are compared with a long double
// (tori) or __float128 (spheres) reference on the same double rays
// (tests/stability/high_precision.h).
// Figures per case: wrong hit/miss decisions on rays that are not tangent
// within rounding, and the largest relative distance error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <random>

#include "core/scene/scene.h"
#include "tests/stability/high_precision.h"
#include "tests/stability/stability_support.h"

namespace lucent {
namespace {

using stability::Real;

struct Tally {
  long rays = 0, decided = 0, wrong = 0;
  double max_rel_error = 0.0;
  double max_rel_error_clear = 0.0;  // on rays 1e-3 r from tangency
};

// The sphere reference (high_precision.h) on Vec3s.
Real sphere_reference(const Vec3& o, const Vec3& d, const Vec3& c, double r, Real& margin) {
  const double oo[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z}, cc[3] = {c.x, c.y, c.z};
  return stability::sphere_reference(oo, dd, cc, r, margin);
}

// A unit direction from o that passes `b` from c; (0, 0, 0) when b >= |c - o|.
Vec3 aim(const Vec3& o, const Vec3& c, double b, double around) {
  Vec3 w = c - o;
  double dist = glm::length(w);
  Vec3 axis = w / dist;
  Vec3 a = std::fabs(axis.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  Vec3 u = glm::normalize(glm::cross(axis, a)), v = glm::cross(axis, u);
  Vec3 side = std::cos(around) * u + std::sin(around) * v;
  double s = b / dist;
  if (!(s < 1.0)) return Vec3(0.0);
  return glm::normalize(std::sqrt(1.0 - s * s) * axis + s * side);
}

std::unique_ptr<Scene> one_object(const ShapeDesc& shape, const Transform& t = Transform()) {
  SceneDesc s;
  s.materials.push_back(MaterialDesc{});
  ObjectDesc o;
  o.shape = shape;
  o.transform = t;
  o.material = 0;
  s.objects.push_back(o);
  return Scene::build(s);
}

// Rays decided within rounding (margin below this) may hit or miss.
constexpr double kTangentMargin = 1e-11;
const double kOffsets[] = {1e-12, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3};

void check(const Scene& scene, const Vec3& o, const Vec3& d, Real want, Real margin, double tangent_margin,
           Tally& tally) {
  AccelHit hit;
  bool got = scene.intersect(Ray{o, d}, kInfinity, RayKind::Camera, hit);
  ++tally.rays;
  if (margin < tangent_margin) return;
  ++tally.decided;
  bool expect = !std::isnan(double(want));
  if (got != expect) {
    if (tally.wrong++ < 3)
      std::printf("  wrong: o (%.17g %.17g %.17g) d (%.17g %.17g %.17g): %s, margin %.3Lg\n", o.x, o.y, o.z, d.x,
                  d.y, d.z, got ? "hit" : "miss", margin);
    return;
  }
  if (!got) return;
  double rel = double(std::fabs(Real(hit.t) - want) / want);
  tally.max_rel_error = std::max(tally.max_rel_error, rel);
  if (margin >= 0.999e-3) tally.max_rel_error_clear = std::max(tally.max_rel_error_clear, rel);
}

void sphere_case(const Vec3& center, double radius, const std::vector<Vec3>& origins, double tangent_margin,
                 std::mt19937_64& rng, Tally& tally) {
  auto scene = one_object(SphereDesc{center, radius});
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Vec3& o : origins)
    for (int k = 0; k < 60; ++k)
      for (double off : kOffsets)
        for (double sign : {1.0, -1.0}) {
          Vec3 d = aim(o, center, radius * (1.0 + sign * off), 2 * kPi * unit(rng));
          if (d == Vec3(0.0)) continue;  // an eye nearer the surface than the offset
          Real margin;
          Real want = sphere_reference(o, d, center, radius, margin);
          check(*scene, o, d, want, margin, tangent_margin, tally);
        }
}

// Asserts the figures: `error_bound` on all decided rays (near tangency the
// distance is ill-conditioned: half the chord, sqrt(r^2 - p^2), carries the
// rounding of p^2 divided by the chord), and 1e-12 on rays 1e-3 r
// from tangency, where only rounding remains.
void report(const char* id, const char* title, const Tally& t, long wrong_bound, double error_bound,
            const char* note) {
  std::printf("FIGURE grazing %s: %ld rays, %ld decided: %ld wrong hit/miss, max relative distance error %.3g "
              "(%.3g at 1e-3 r from tangency)\n",
              id, t.rays, t.decided, t.wrong, t.max_rel_error, t.max_rel_error_clear);
  EXPECT_LE(t.wrong, wrong_bound) << id;
  EXPECT_LT(t.max_rel_error, error_bound) << id;
  EXPECT_LT(t.max_rel_error_clear, 1e-12) << id;
  EXPECT_GT(t.decided, t.rays / 4) << id;
  stability::record_figure({std::string("grazing_") + id + "_decisions", "grazing", title,
                            "wrong hit/miss decisions", "rays", double(t.wrong), std::nullopt, double(wrong_bound),
                            double(t.decided), note});
  stability::record_figure({std::string("grazing_") + id + "_distance", "grazing", title,
                            "largest relative distance error", "", t.max_rel_error, std::nullopt, error_bound, 0.0,
                            note});
}

TEST(StabilityGrazing, UnitSphereTangentRays) {
  std::mt19937_64 rng(1);
  Tally t;
  Vec3 c(3.0, -2.0, 5.0);
  sphere_case(c, 1.0, {c + Vec3(10, 0, 0), c + Vec3(-3, 7, 2), c + Vec3(0.5, -1, -20)}, kTangentMargin, rng, t);
  // Measured 3.3e-12 at offset 1e-10.
  report("unit_sphere", "Rays tangent to a unit sphere (offsets 1e-12..1e-3 of r)", t, 0, 2e-11,
         "reference: long double; rays within 1e-11 r of tangency not counted");
}

TEST(StabilityGrazing, SmallSphereFarAway) {
  std::mt19937_64 rng(2);
  Tally t;
  // r 1e-3 at 1e6: a double direction resolves 1e-16 rad, 2e-10 at that
  // distance, 2e-7 of the radius. Sphere::intersect_all counts a ray whose
  // closest offset is within 8 eps (r + |oc|) of r as tangent (one hit): 1.8e-6
  // r here, and measured: 71 of 216 rays that miss by 1e-6 r are tangent hits
  // (their hit points lie 1e-9 from the surface). Rays within 5e-6 r of
  // tangency are therefore not counted.
  Vec3 c = glm::normalize(Vec3(0.3, 0.2, 1.0)) * 1e6;
  sphere_case(c, 1e-3, {Vec3(0.0), Vec3(1.0, -2.0, 0.5)}, 5e-6, rng, t);
  report("far_small_sphere", "Rays tangent to a sphere of radius 1e-3 at 1e6", t, 0, 1e-9,
         "rays within 5e-6 r of tangency not counted: Sphere's tangent tolerance is 1.8e-6 r there");
}

TEST(StabilityGrazing, HugeSphereGroundAtGrazingAngles) {
  std::mt19937_64 rng(3);
  Tally t;
  const double radius = 1e7;
  Vec3 c(0.0, -radius, 0.0);
  std::vector<Vec3> origins;
  for (double h : {1e-2, 1.0, 100.0}) origins.push_back(Vec3(0.0, h, 0.0));
  // Ground-level double positions are 2e-9 apart near 1e7: near tangency
  // |perp|^2 carries 4e-2 of rounding, which the chord divides: measured
  // 1.1e-7 at offsets 1e-10 .. 1e-8. Before Sphere computed origin - center
  // exactly, rays clear of tangency were 2.2e-8 off too (and the ground got
  // acne: test_stability_horizon).
  sphere_case(c, radius, origins, 1e-11, rng, t);
  report("huge_sphere_ground", "Rays at the horizon of a sphere of radius 1e7 (the ground), eye 1e-2..1e2 up", t, 0,
         3e-7, "rays within 1e-11 r of tangency not counted");
}

TEST(StabilityGrazing, TorusTubeTangentRaysThroughTheScene) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double major = 1.0, minor = 0.25;
  const Vec3 at(2.0, -1.0, 4.0);
  auto scene = one_object(TorusDesc{major, minor}, Transform::translate(at));
  Tally t;
  for (int i = 0; i < 400; ++i) {
    double phi = 2 * kPi * unit(rng), theta = 2 * kPi * unit(rng), angle = 2 * kPi * unit(rng);
    Vec3 radial(std::cos(phi), 0, std::sin(phi));
    Vec3 n = std::cos(theta) * radial + Vec3(0, std::sin(theta), 0);
    Vec3 p = major * radial + minor * n;
    Vec3 a = std::fabs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    Vec3 u = glm::normalize(glm::cross(n, a)), v = glm::cross(n, u);
    Vec3 dir = std::cos(angle) * u + std::sin(angle) * v;
    for (double off : kOffsets)
      for (double sign : {1.0, -1.0}) {
        Vec3 o = at + p + sign * off * minor * n - 4.0 * dir;
        // The reference in the torus' frame: the translation is exact in long double.
        Vec3 local = o - at;
        const double ol[3] = {local.x, local.y, local.z}, dl[3] = {dir.x, dir.y, dir.z};
        stability::TorusReference ref = stability::torus_reference(ol, dl, major, minor);
        Real want = NAN;
        for (Real x : ref.t)
          if (x > 0) {
            want = x;
            break;
          }
        // `local` is rounded from o - at: the scene's own transform rounds the same way.
        check(*scene, o, dir, want, ref.margin, kTangentMargin, t);
      }
  }
  report("torus_tube", "Rays tangent to a torus' tube, through the Scene (offsets 1e-12..1e-3 of r)", t, 0, 1e-9,
         "reference: long double quartic; rays within 1e-11 r of tangency not counted");
}

}  // namespace
}  // namespace lucent
