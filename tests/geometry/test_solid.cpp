// Tests for the Solid tree: placed leaves under transforms, POV-Ray CSG
// crossings, normals and membership for union / merge / intersection /
// difference / inverse, spans, bounds, random consistency between crossings
// and inside(), and a hot path that allocates nothing.
#include "core/geometry/solid.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "core/geometry/box.h"
#include "core/geometry/disc.h"
#include "core/geometry/sphere.h"
#include "core/geometry/torus.h"
#include "core/geometry/triangle.h"

// Counting global allocator, to check that intersect_all allocates nothing.
// (GCC's -Wmismatched-new-delete cannot tell that this pair is the global one.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop

namespace lucent {
namespace {

using Op = SolidCsg::Op;
using SolidPtr = std::unique_ptr<Solid>;

SolidPtr sphere(const Vec3& c, double r, const Transform& t = {}) {
  return std::make_unique<SolidLeaf>(std::make_unique<Sphere>(c, r), t);
}
SolidPtr box(const Vec3& a, const Vec3& b, const Transform& t = {}) {
  return std::make_unique<SolidLeaf>(std::make_unique<Box>(a, b), t);
}
SolidPtr inverse(SolidPtr s) {
  s->set_inverted(!s->inverted());
  return s;
}
template <typename... Ts>
SolidPtr csg(Op op, Ts... children) {
  std::vector<SolidPtr> v;
  (v.push_back(std::move(children)), ...);
  return std::make_unique<SolidCsg>(op, std::move(v));
}

// Two unit spheres overlapping on the x axis: A spans x in [-1.5, 0.5], B [-0.5, 1.5].
SolidPtr sphere_a() {
  return sphere({-0.5, 0, 0}, 1.0);
}
SolidPtr sphere_b() {
  return sphere({0.5, 0, 0}, 1.0);
}

// Along +x from x = -10, so t = x + 10.
const Ray kAlongX{{-10.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};

SurfaceHits hits_of(const Solid& s, const Ray& ray = kAlongX) {
  SurfaceHits out;
  s.intersect_all(ray, 0.0, kInfinity, out);
  return out;
}

std::vector<double> xs_of(const SurfaceHits& h) {
  std::vector<double> xs;
  for (auto& x : h) xs.push_back(x.t - 10.0);
  return xs;
}

void expect_xs(const Solid& s, const std::vector<double>& expected) {
  auto xs = xs_of(hits_of(s));
  ASSERT_EQ(xs.size(), expected.size());
  for (size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(xs[i], expected[i], 1e-12) << i;
}

// World normal's x at each crossing of kAlongX.
std::vector<double> normal_xs(const Solid& s) {
  std::vector<double> nx;
  for (auto& h : hits_of(s)) nx.push_back(h.leaf->world_normal(kAlongX.at(h.t), h).x);
  return nx;
}

void expect_vec(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

void expect_spans(const Solid& s, const std::vector<Span>& expected, const Ray& ray = kAlongX,
                  double tmin = 0.0, double tmax = 100.0) {
  auto spans = solid_spans(s, ray, tmin, tmax);
  ASSERT_EQ(spans.size(), expected.size());
  for (size_t i = 0; i < spans.size(); ++i) {
    EXPECT_NEAR(spans[i].t0, expected[i].t0, 1e-12) << i;
    EXPECT_NEAR(spans[i].t1, expected[i].t1, 1e-12) << i;
  }
}

// ---- Leaves ---------------------------------------------------------------

TEST(SolidLeaf, TranslatedSphereHitsAndNormals) {
  auto s = sphere({0, 0, 0}, 1.0, Transform::translate({3, 0, 0}));
  expect_xs(*s, {2.0, 4.0});
  auto nx = normal_xs(*s);
  EXPECT_NEAR(nx[0], -1.0, 1e-12);
  EXPECT_NEAR(nx[1], 1.0, 1e-12);
  EXPECT_TRUE(s->inside({3.5, 0, 0}));
  EXPECT_FALSE(s->inside({0, 0, 0}));
}

TEST(SolidLeaf, NonUniformScaleSharesTAndUsesInverseTransposeNormals) {
  SolidLeaf leaf(std::make_unique<Sphere>(Vec3(0.0), 1.0), Transform::scale({2, 1, 1}), 7, 3);
  EXPECT_EQ(leaf.material(), 7);
  EXPECT_EQ(leaf.object(), 3);
  // An unnormalised world direction: t stays the world parameter.
  Ray ray{{-10.0, 0.0, 0.0}, {2.0, 0.0, 0.0}};
  auto h = hits_of(leaf, ray);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_NEAR(h[0].t, 4.0, 1e-12);  // x = -2
  EXPECT_NEAR(h[1].t, 6.0, 1e-12);  // x = +2
  // On the ellipsoid x^2/4 + y^2 + z^2 = 1 the outward normal is along (x/4, y, z).
  double a = 0.6;
  Vec3 p(2.0 * std::cos(a), std::sin(a), 0.0);
  Ray outward{{0, 0, 0}, p};  // from the centre, leaving at t = 1
  auto g = hits_of(leaf, outward);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_NEAR(g[0].t, 1.0, 1e-12);
  expect_vec(leaf.world_normal(p, g[0]), glm::normalize(Vec3(p.x / 4.0, p.y, 0.0)), 1e-12);
  expect_vec(leaf.local_point({2, 0, 0}), {1, 0, 0});
}

TEST(SolidLeaf, RotatedBox) {
  // 2 long in x, rotated 90 degrees about z: now 2 long in y, 1 thick in x.
  auto b = box({-1, -0.5, -0.5}, {1, 0.5, 0.5}, Transform::rotate({0, 0, 90}));
  expect_xs(*b, {-0.5, 0.5});
  EXPECT_TRUE(b->inside({0, 0.9, 0}));
  EXPECT_FALSE(b->inside({0.9, 0, 0}));
  Bounds bb = b->bounds();
  expect_vec(bb.lo, {-0.5, -1, -0.5});
  expect_vec(bb.hi, {0.5, 1, 0.5});
}

TEST(SolidLeaf, InverseFlipsInsideNormalsAndBounds) {
  auto s = inverse(sphere({0, 0, 0}, 1.0));
  EXPECT_FALSE(s->inside({0, 0, 0}));
  EXPECT_TRUE(s->inside({2, 0, 0}));
  auto nx = normal_xs(*s);
  ASSERT_EQ(nx.size(), 2u);
  EXPECT_NEAR(nx[0], 1.0, 1e-12);  // points into the sphere: outward of the complement
  EXPECT_NEAR(nx[1], -1.0, 1e-12);
  EXPECT_FALSE(s->bounds().finite());
  for (auto& h : hits_of(*s)) EXPECT_TRUE(h.flip);
}

// ---- CSG crossings and normals ----------------------------------------------

TEST(SolidCsg, UnionKeepsInternalSurfacesMergeDropsThem) {
  auto u = csg(Op::Union, sphere_a(), sphere_b());
  expect_xs(*u, {-1.5, -0.5, 0.5, 1.5});
  auto m = csg(Op::Merge, sphere_a(), sphere_b());
  expect_xs(*m, {-1.5, 1.5});
  // The same solid either way.
  expect_spans(*u, {{8.5, 11.5}});
  expect_spans(*m, {{8.5, 11.5}});
  EXPECT_TRUE(u->inside({0, 0, 0}));
  EXPECT_TRUE(m->inside({-1.2, 0, 0}));
  EXPECT_FALSE(m->inside({0, 0, 1.1}));
}

TEST(SolidCsg, IntersectionKeepsCrossingsInsideTheOthers) {
  auto i = csg(Op::Intersection, sphere_a(), sphere_b());
  expect_xs(*i, {-0.5, 0.5});
  auto nx = normal_xs(*i);
  EXPECT_NEAR(nx[0], -1.0, 1e-12);  // B's entry
  EXPECT_NEAR(nx[1], 1.0, 1e-12);   // A's exit
  EXPECT_TRUE(i->inside({0, 0, 0}));
  EXPECT_FALSE(i->inside({-1.0, 0, 0}));
  expect_spans(*i, {{9.5, 10.5}});
}

TEST(SolidCsg, DifferenceKeepsSubtractedSurfaceWithFlippedNormal) {
  auto d = csg(Op::Difference, sphere_a(), sphere_b());
  expect_xs(*d, {-1.5, -0.5});
  auto h = hits_of(*d);
  EXPECT_FALSE(h[0].flip);
  EXPECT_TRUE(h[1].flip);  // B's surface, inside A
  auto nx = normal_xs(*d);
  EXPECT_NEAR(nx[0], -1.0, 1e-12);
  EXPECT_NEAR(nx[1], 1.0, 1e-12);  // B's outward is -x; the remaining solid ends here facing +x
  EXPECT_TRUE(d->inside({-1.0, 0, 0}));
  EXPECT_FALSE(d->inside({0, 0, 0}));
  expect_spans(*d, {{8.5, 9.5}});
  // The subtracted child is stored inverted, as POV-Ray's parser does.
  auto* node = dynamic_cast<SolidCsg*>(d.get());
  ASSERT_NE(node, nullptr);
  EXPECT_FALSE(node->children()[0]->inverted());
  EXPECT_TRUE(node->children()[1]->inverted());
}

TEST(SolidCsg, DifferenceOfSeveralAndOfAnAlreadyInvertedChild) {
  // Box x in [-3, 3] minus spheres at -2 and +2 (radius 0.5): [-1.5, 1.5] is left
  // plus the slivers [-3, -2.5] and [2.5, 3].
  auto d = csg(Op::Difference, box({-3, -1, -1}, {3, 1, 1}), sphere({-2, 0, 0}, 0.5),
               sphere({2, 0, 0}, 0.5));
  expect_xs(*d, {-3, -2.5, -1.5, 1.5, 2.5, 3});
  expect_spans(*d, {{7, 7.5}, {8.5, 11.5}, {12.5, 13}});
  // difference { A, inverse B } is A intersected with B.
  auto di = csg(Op::Difference, sphere_a(), inverse(sphere_b()));
  expect_xs(*di, {-0.5, 0.5});
  for (auto& hit : hits_of(*di)) EXPECT_FALSE(hit.flip);
}

TEST(SolidCsg, SubtractingAUnionDropsItsInternalSurfaces) {
  // POV-Ray inverts the subtracted union into an intersection of inverses, so
  // the union's crossings inside itself vanish.
  auto d =
      csg(Op::Difference, box({-2, -2, -2}, {2, 2, 2}), csg(Op::Union, sphere_a(), sphere_b()));
  expect_xs(*d, {-2.0, -1.5, 1.5, 2.0});
  auto nx = normal_xs(*d);
  EXPECT_NEAR(nx[0], -1.0, 1e-12);
  EXPECT_NEAR(nx[1], 1.0, 1e-12);
  EXPECT_NEAR(nx[2], -1.0, 1e-12);
  EXPECT_NEAR(nx[3], 1.0, 1e-12);
  expect_spans(*d, {{8, 8.5}, {11.5, 12}});
}

TEST(SolidCsg, InvertedUnionBehavesAsIntersectionOfInverses) {
  auto u = inverse(csg(Op::Union, sphere_a(), sphere_b()));
  expect_xs(*u, {-1.5, 1.5});  // no internal surfaces
  auto nx = normal_xs(*u);
  EXPECT_NEAR(nx[0], 1.0, 1e-12);
  EXPECT_NEAR(nx[1], -1.0, 1e-12);
  EXPECT_FALSE(u->inside({0, 0, 0}));
  EXPECT_TRUE(u->inside({5, 0, 0}));
  expect_spans(*u, {{0, 8.5}, {11.5, 100}});
  EXPECT_FALSE(u->bounds().finite());
}

TEST(SolidCsg, InvertedIntersectionAndDifference) {
  auto i = inverse(csg(Op::Intersection, sphere_a(), sphere_b()));
  expect_xs(*i, {-0.5, 0.5});
  auto nx = normal_xs(*i);
  EXPECT_NEAR(nx[0], 1.0, 1e-12);
  EXPECT_NEAR(nx[1], -1.0, 1e-12);
  EXPECT_TRUE(i->inside({-1.0, 0, 0}));
  EXPECT_FALSE(i->inside({0, 0, 0}));
  auto d = inverse(csg(Op::Difference, sphere_a(), sphere_b()));
  expect_xs(*d, {-1.5, -0.5});
  nx = normal_xs(*d);
  EXPECT_NEAR(nx[0], 1.0, 1e-12);
  EXPECT_NEAR(nx[1], -1.0, 1e-12);
  expect_spans(*d, {{0, 8.5}, {9.5, 100}});
}

TEST(SolidCsg, PointsOnAnotherChildsSurfaceFollowThatShapesRule) {
  // Adjacent boxes sharing the face x = 1; a box's faces count as inside, so
  // the shared face is inside the other child: merge drops it from both.
  auto m = csg(Op::Merge, box({0, -1, -1}, {1, 1, 1}), box({1, -1, -1}, {2, 1, 1}));
  expect_xs(*m, {0.0, 2.0});
  auto u = csg(Op::Union, box({0, -1, -1}, {1, 1, 1}), box({1, -1, -1}, {2, 1, 1}));
  expect_xs(*u, {0.0, 1.0, 1.0, 2.0});
  expect_spans(*u, {{10, 12}});
  // Overlapping boxes: the difference [0, 2] - [1, 3] ends at B's face x = 1.
  auto d = csg(Op::Difference, box({0, -1, -1}, {2, 1, 1}), box({1, -1, -1}, {3, 1, 1}));
  expect_xs(*d, {0.0, 1.0});
}

TEST(SolidCsg, NestedTransformedCsgWithTorus) {
  // A torus (R 2, r 0.5) rotated to stand in the x-y plane, scaled 2x in x,
  // intersected with the half space x > 0 (a big box).
  Transform t = Transform::rotate({90, 0, 0}).then(Transform::scale({2, 1, 1}));
  auto tor = std::make_unique<SolidLeaf>(std::make_unique<Torus>(2.0, 0.5), t);
  auto i = csg(Op::Intersection, std::move(tor), box({0, -10, -10}, {10, 10, 10}));
  // Along x: torus crossings at x = 2 * {-2.5, -1.5, 1.5, 2.5}; only x > 0 kept.
  expect_xs(*i, {3.0, 5.0});
  auto nx = normal_xs(*i);
  EXPECT_NEAR(nx[0], -1.0, 1e-9);
  EXPECT_NEAR(nx[1], 1.0, 1e-9);
}

TEST(SolidCsg, TrianglesHaveNoInsideSoIntersectionsClipThem) {
  auto tri = std::make_unique<SolidLeaf>(
      std::make_unique<Triangle>(Vec3(0, -1, -1), Vec3(0, 1, -1), Vec3(0, 0, 2)), Transform());
  auto u = csg(Op::Union, sphere_a(), std::move(tri));
  expect_xs(*u, {-1.5, 0.0, 0.5});
  auto tri2 = std::make_unique<SolidLeaf>(
      std::make_unique<Triangle>(Vec3(0, -1, -1), Vec3(0, 1, -1), Vec3(0, 0, 2)), Transform());
  // The triangle's crossing lies inside the sphere and is kept; the sphere's
  // crossings are never inside the triangle and go: the triangle clipped to
  // the sphere, as POV-Ray renders it.
  auto i = csg(Op::Intersection, sphere_a(), std::move(tri2));
  expect_xs(*i, {0.0});
  EXPECT_FALSE(i->inside({0, 0, 0}));
}

TEST(SolidCsg, MembershipIsNotLimitedToAChildsBounds) {
  // A small disc's inside is the whole half-space y < 0 (POV-Ray), far beyond
  // its bounds: the sphere's crossings below the plane survive.
  auto disc = std::make_unique<SolidLeaf>(std::make_unique<Disc>(Vec3(0.0), Vec3(0, 1, 0), 0.1),
                                          Transform());
  auto i = csg(Op::Intersection, sphere({0, 0, 0}, 1.0), std::move(disc));
  Ray below{{-10.0, -0.5, 0.0}, {1.0, 0.0, 0.0}};
  auto h = hits_of(*i, below);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_NEAR(h[0].t, 10.0 - std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(h[1].t, 10.0 + std::sqrt(0.75), 1e-12);
  EXPECT_TRUE(hits_of(*i, {{-10.0, 0.5, 0.0}, {1.0, 0.0, 0.0}}).empty());
}

// ---- Bounds -----------------------------------------------------------------

TEST(SolidCsg, Bounds) {
  auto u = csg(Op::Union, sphere_a(), sphere_b());
  expect_vec(u->bounds().lo, {-1.5, -1, -1});
  expect_vec(u->bounds().hi, {1.5, 1, 1});
  auto i = csg(Op::Intersection, sphere_a(), sphere_b());
  expect_vec(i->bounds().lo, {-0.5, -1, -1});
  expect_vec(i->bounds().hi, {0.5, 1, 1});
  auto d = csg(Op::Difference, sphere_a(), sphere_b());
  expect_vec(d->bounds().lo, {-1.5, -1, -1});
  expect_vec(d->bounds().hi, {0.5, 1, 1});
  auto disjoint = csg(Op::Intersection, sphere({-5, 0, 0}, 1), sphere({5, 0, 0}, 1));
  EXPECT_TRUE(disjoint->bounds().empty());
  EXPECT_TRUE(hits_of(*disjoint).empty());
  auto inv = inverse(csg(Op::Merge, sphere_a(), sphere_b()));
  EXPECT_FALSE(inv->bounds().finite());
  EXPECT_FALSE(inv->bounds().empty());
  auto with_inverse = csg(Op::Union, sphere_a(), inverse(sphere_b()));
  EXPECT_FALSE(with_inverse->bounds().finite());
}

TEST(SolidCsg, RayMeetsBounds) {
  Bounds b{{-1, -1, -1}, {1, 1, 1}};
  EXPECT_TRUE(ray_meets_bounds(b, kAlongX, 0, kInfinity));
  EXPECT_FALSE(ray_meets_bounds(b, kAlongX, 0, 8.0));
  EXPECT_FALSE(ray_meets_bounds(b, {{-10, 2, 0}, {1, 0, 0}}, 0, kInfinity));
  EXPECT_TRUE(ray_meets_bounds(Bounds::infinite(), kAlongX, 0, 1.0));
  EXPECT_FALSE(ray_meets_bounds(Bounds{}, kAlongX, 0, kInfinity));
  Bounds flat{{-1, -1, 0}, {1, 1, 0}};  // a triangle's
  EXPECT_TRUE(ray_meets_bounds(flat, {{0.5, 0.5, 3}, {0, 0, -1}}, 0, kInfinity));
}

// ---- Random consistency ---------------------------------------------------

// Spans agree with inside() sampled along the ray, and for merge,
// intersection and difference every crossing is a real boundary.
void check_consistency(const Solid& s, bool crossings_are_boundaries, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int boundary_checks = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Vec3 o(6 * u(rng), 6 * u(rng), 6 * u(rng));
    Vec3 target(1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng));
    Ray ray{o, (target - o) * (0.5 + u(rng) * 0.4)};
    auto spans = solid_spans(s, ray, 0.0, 10.0);
    for (int k = 0; k < 500; ++k) {
      double t = 10.0 * (k + 0.5) / 500.0;
      bool in_span = false, near_edge = false;
      for (auto& sp : spans) {
        in_span = in_span || (t > sp.t0 && t < sp.t1);
        near_edge = near_edge || std::abs(t - sp.t0) < 1e-7 || std::abs(t - sp.t1) < 1e-7;
      }
      if (!near_edge) {
        ASSERT_EQ(in_span, s.inside(ray.at(t))) << "trial " << trial << " t " << t;
      }
    }
    if (!crossings_are_boundaries) continue;
    SurfaceHits hits;
    s.intersect_all(ray, 0.0, 10.0, hits);
    for (size_t k = 0; k < hits.size(); ++k) {
      double t = hits[k].t, dt = 1e-7;
      if ((k > 0 && t - hits[k - 1].t < 4 * dt) ||
          (k + 1 < hits.size() && hits[k + 1].t - t < 4 * dt)) {
        continue;
      }
      bool before = s.inside(ray.at(t - dt)), after = s.inside(ray.at(t + dt));
      ASSERT_NE(before, after) << "trial " << trial << " crossing " << k;
      // The normal points out of the solid: against the ray when entering.
      Vec3 n = hits[k].leaf->world_normal(ray.at(t), hits[k]);
      double facing = glm::dot(n, ray.direction);
      if (std::abs(facing) > 1e-6 * glm::length(ray.direction)) {
        EXPECT_EQ(facing < 0.0, after) << "trial " << trial << " crossing " << k;
      }
      ++boundary_checks;
    }
  }
  if (crossings_are_boundaries) {
    EXPECT_GT(boundary_checks, 30);
  }
}

SolidPtr transformed_scene(Op op) {
  Transform tb = Transform::scale({1.5, 0.7, 1.0}).then(Transform::rotate({20, 35, -10}));
  Transform ts = Transform::scale({1.0, 2.0, 0.8})
                     .then(Transform::rotate({-40, 10, 70}))
                     .then(Transform::translate({0.4, -0.2, 0.3}));
  return csg(op, box({-1, -1, -1}, {1, 1, 1}, tb), sphere({0, 0, 0}, 1.0, ts),
             sphere({-1, 0.5, 0}, 0.6));
}

TEST(SolidCsg, RandomRaysUnion) {
  check_consistency(*transformed_scene(Op::Union), false, 1);
}
TEST(SolidCsg, RandomRaysMerge) {
  check_consistency(*transformed_scene(Op::Merge), true, 2);
}
TEST(SolidCsg, RandomRaysIntersection) {
  check_consistency(*transformed_scene(Op::Intersection), true, 3);
}
TEST(SolidCsg, RandomRaysDifference) {
  check_consistency(*transformed_scene(Op::Difference), true, 4);
}
TEST(SolidCsg, RandomRaysInvertedNested) {
  auto s = csg(
      Op::Difference, inverse(transformed_scene(Op::Difference)),
      sphere({0, 0, 0}, 1.2, Transform::scale({1, 1.5, 1}).then(Transform::translate({1, 0, 0}))));
  check_consistency(*inverse(std::move(s)), true, 5);
}

// ---- Hot path ---------------------------------------------------------------

TEST(SolidCsg, IntersectAllAllocatesNothingOnceWarm) {
  auto s = csg(Op::Difference, transformed_scene(Op::Merge), transformed_scene(Op::Intersection),
               csg(Op::Union, sphere_a(), sphere_b()));
  SurfaceHits out;
  out.reserve(64);
  Ray ray{{-10.0, 0.1, 0.05}, {1.0, 0.01, 0.02}};
  s->intersect_all(ray, 0.0, kInfinity, out);  // warms the per-thread scratch
  ASSERT_FALSE(out.empty());
  long before = g_allocations.load();
  ::operator delete(::operator new(16));        // a direct call, which may not be elided
  ASSERT_EQ(g_allocations.load(), before + 1);  // the counter does count
  before = g_allocations.load();
  for (int k = 0; k < 100; ++k) {
    out.clear();
    s->intersect_all(ray, 0.0, kInfinity, out);
  }
  EXPECT_EQ(g_allocations.load(), before);
}

TEST(SolidCsg, AppendsAfterExistingContentSorted) {
  auto u = csg(Op::Union, sphere_b(), sphere_a());
  SurfaceHits out(1);
  out[0].t = 99.0;
  u->intersect_all(kAlongX, 0.0, kInfinity, out);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[0].t, 99.0);
  for (size_t i = 2; i < out.size(); ++i) EXPECT_LT(out[i - 1].t, out[i].t);
}

}  // namespace
}  // namespace lucent
