// CSG nodes with many children: the box hierarchy's queries against brute
// force, a flat node of n children (which uses the hierarchy) against the
// same children nested in groups of at most eight (which test every child),
// for every op, with inverted children, discs (half-space insides) and
// transforms; and the inside boxes each closed shape promises.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "core/geometry/box.h"
#include "core/geometry/box_hierarchy.h"
#include "core/geometry/cone.h"
#include "core/geometry/cylinder.h"
#include "core/geometry/disc.h"
#include "core/geometry/lathe.h"
#include "core/geometry/prism.h"
#include "core/geometry/solid.h"
#include "core/geometry/sphere.h"
#include "core/geometry/superellipsoid.h"
#include "core/geometry/torus.h"

namespace lucent {
namespace {

using Op = SolidCsg::Op;
using SolidPtr = std::unique_ptr<Solid>;

TEST(BoxHierarchy, QueriesMatchBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0), size(0.1, 3.0);
  std::vector<Bounds> boxes;
  for (int i = 0; i < 300; ++i) {
    Vec3 lo(u(rng), u(rng), u(rng));
    boxes.push_back({lo, lo + Vec3(size(rng), size(rng), size(rng))});
  }
  boxes[17] = Bounds{};                  // empty: never reported
  boxes[42] = Bounds::infinite();        // infinite: always reported
  boxes[43] = {Vec3(-kInfinity, 0, 0), Vec3(kInfinity, 1, 1)};  // infinite along x
  BoxHierarchy h(boxes);
  for (int k = 0; k < 500; ++k) {
    Ray ray{{u(rng), u(rng), u(rng)}, glm::normalize(Vec3(u(rng), u(rng), u(rng)))};
    std::vector<uint32_t> got, want;
    h.ray_query(ray, 0.0, 8.0, got);
    for (uint32_t i = 0; i < boxes.size(); ++i)
      if (i == 42 || i == 43 || (i != 17 && ray_meets_bounds(boxes[i], ray, 0.0, 8.0)))
        want.push_back(i);
    ASSERT_EQ(got, want) << k;
    Vec3 p(u(rng), u(rng), u(rng));
    got.clear();
    want.clear();
    h.point_query(p, got);
    for (uint32_t i = 0; i < boxes.size(); ++i) {
      const Bounds& b = boxes[i];
      bool in = p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y &&
                p.z >= b.lo.z && p.z <= b.hi.z;
      if (i == 42 || i == 43 || (i != 17 && in)) want.push_back(i);
    }
    ASSERT_EQ(got, want) << k;
  }
}

TEST(BoxHierarchy, QueriesAppendAfterWhatTheOutputHolds) {
  BoxHierarchy h({{Vec3(0), Vec3(1)}, {Vec3(2), Vec3(3)}});
  std::vector<uint32_t> out = {99};
  h.point_query(Vec3(2.5), out);
  EXPECT_EQ(out, (std::vector<uint32_t>{99, 1}));
}

// A random child: spheres, boxes, cylinders (some open) and tori, some
// under rotations; with `allow_inverse` one in five is inverted. Closely
// gathered children (an intersection's) are large, so that they share a
// volume, and their inverted ones small spheres (holes in it).
SolidPtr random_child(std::mt19937& rng, bool allow_inverse, double spread) {
  const bool gathered = spread < 1.0;
  std::uniform_real_distribution<double> u(-spread, spread), a(0.0, 180.0);
  std::uniform_real_distribution<double> r(gathered ? 2.0 : 0.3, gathered ? 3.0 : 1.2);
  std::uniform_real_distribution<double> hole(0.2, 0.5);
  std::uniform_int_distribution<int> kind(0, gathered ? 2 : 3), coin(0, 4);
  const bool invert = allow_inverse && coin(rng) == 0;
  Vec3 c(u(rng), u(rng) * 0.5, u(rng));
  Transform t = Transform::rotate({a(rng), a(rng), 0.0}).then(Transform::translate(c));
  std::unique_ptr<Shape> s;
  if (invert && gathered) {
    s = std::make_unique<Sphere>(Vec3(u(rng) * 8.0, 0.0, u(rng) * 8.0), hole(rng));
  } else {
    switch (kind(rng)) {
      case 0: s = std::make_unique<Sphere>(Vec3(0), r(rng)); break;
      case 1: s = std::make_unique<Box>(Vec3(-r(rng)), Vec3(r(rng))); break;
      case 2: s = std::make_unique<Cylinder>(Vec3(0, -1, 0), Vec3(0, 1, 0), r(rng), coin(rng) == 0); break;
      default: s = std::make_unique<Torus>(r(rng) + 0.3, 0.25); break;
    }
  }
  SolidPtr leaf = std::make_unique<SolidLeaf>(std::move(s), t);
  leaf->set_inverted(invert);
  return leaf;
}

// `n` random children and, last, one without an inside box, which the node
// asks at every point: a disc (its inside is a half-space), or for gathered
// children a clipped sphere. `spread`: how far the centres scatter (small
// for intersections, which are empty otherwise). Scattered children with
// `allow_inverse` get one inverted child, a sphere of radius 5 (more would
// leave a union everything and a merge no surface).
std::vector<SolidPtr> children(uint32_t seed, int n, bool allow_inverse, double spread = 4.0) {
  std::mt19937 rng(seed);
  std::vector<SolidPtr> v;
  const bool gathered = spread < 1.0;
  for (int i = 0; i + 1 < n; ++i) {
    v.push_back(random_child(rng, allow_inverse && gathered, spread));
    if (i == 3 && allow_inverse && !gathered) {
      v.back() = std::make_unique<SolidLeaf>(std::make_unique<Sphere>(Vec3(0.3), 5.0), Transform());
      v.back()->set_inverted(true);
    }
  }
  if (gathered) {
    // An intersection's bounds are the intersection of its children's, which
    // for a disc is a thin slab (as in POV-Ray): the nested reference would
    // cut its groups to it. A clipped sphere has no inside box either.
    std::vector<SolidPtr> clip;
    clip.push_back(std::make_unique<SolidLeaf>(std::make_unique<Box>(Vec3(-2.2), Vec3(2.2)),
                                               Transform()));
    v.push_back(std::make_unique<SolidClipped>(
        std::make_unique<SolidLeaf>(std::make_unique<Sphere>(Vec3(0), 2.8), Transform()),
        std::move(clip)));
    return v;
  }
  v.push_back(std::make_unique<SolidLeaf>(
      std::make_unique<Disc>(Vec3(0), Vec3(0.3, 1.0, 0.1), 2.5 + spread, 0.0),
      Transform::translate({0.5, -3.5, 0.2})));
  return v;
}

// For a difference: the same children with a large box first, for the others
// to cut holes in.
std::vector<SolidPtr> block_then_children(uint32_t seed, int n, bool allow_inverse) {
  std::vector<SolidPtr> v = children(seed, n, allow_inverse);
  v.front() = std::make_unique<SolidLeaf>(std::make_unique<Box>(Vec3(-4.5), Vec3(4.5)), Transform());
  return v;
}

// The same children nested so that no node has more than eight: for union,
// merge and intersection a node of groups of the op; for a difference, the
// first child minus merges of the others. An inverted union keeps the
// crossings of a merge (solid.h), so its groups are merges. Every node here
// tests its children one by one.
SolidPtr nested(Op op, std::vector<SolidPtr> kids, bool inverted) {
  if (op == Op::Difference) {
    SolidPtr first = std::move(kids.front());
    std::vector<SolidPtr> rest;
    for (size_t i = 1; i < kids.size(); ++i) rest.push_back(std::move(kids[i]));
    std::vector<SolidPtr> top;
    top.push_back(std::move(first));
    for (size_t i = 0; i < rest.size(); i += 7) {
      std::vector<SolidPtr> group;
      for (size_t j = i; j < std::min(rest.size(), i + 7); ++j) group.push_back(std::move(rest[j]));
      top.push_back(std::make_unique<SolidCsg>(Op::Merge, std::move(group)));
    }
    EXPECT_LE(top.size(), 8u);
    return std::make_unique<SolidCsg>(Op::Difference, std::move(top));
  }
  std::vector<SolidPtr> groups;
  for (size_t i = 0; i < kids.size(); i += 7) {
    std::vector<SolidPtr> group;
    for (size_t j = i; j < std::min(kids.size(), i + 7); ++j) group.push_back(std::move(kids[j]));
    Op group_op = op == Op::Union && inverted ? Op::Merge : op;
    groups.push_back(std::make_unique<SolidCsg>(group_op, std::move(group)));
  }
  EXPECT_LE(groups.size(), 8u);
  return std::make_unique<SolidCsg>(op, std::move(groups));
}

void expect_same_solid(const Solid& flat, const Solid& reference, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  int crossings = 0, inside = 0;
  for (int k = 0; k < 3000; ++k) {
    Ray ray{{u(rng), u(rng), u(rng)}, glm::normalize(Vec3(u(rng), u(rng), u(rng)))};
    SurfaceHits a, b;
    flat.intersect_all(ray, 0.0, 20.0, a);
    reference.intersect_all(ray, 0.0, 20.0, b);
    ASSERT_EQ(a.size(), b.size()) << "ray " << k;
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].t, b[i].t) << "ray " << k << " crossing " << i;
      ASSERT_EQ(a[i].flip, b[i].flip) << "ray " << k << " crossing " << i;
    }
    crossings += int(a.size());
    SurfaceHit ha, hb;
    bool fa = flat.intersect_nearest(ray, 0.0, 20.0, ha);
    bool fb = reference.intersect_nearest(ray, 0.0, 20.0, hb);
    ASSERT_EQ(fa, fb) << "ray " << k;
    if (fa) {
      ASSERT_EQ(ha.t, hb.t) << "ray " << k;
      // The two trees hold equal copies of each leaf (inverted in one and
      // not in the other, for a difference): the same leaf has the same
      // shape bounds and transform.
      ASSERT_EQ(ha.leaf->shape().bounds().lo, hb.leaf->shape().bounds().lo) << "ray " << k;
      ASSERT_EQ(ha.leaf->shape().bounds().hi, hb.leaf->shape().bounds().hi) << "ray " << k;
      ASSERT_EQ(ha.leaf->transform().matrix(), hb.leaf->transform().matrix()) << "ray " << k;
      ASSERT_EQ(ha.local.face, hb.local.face) << "ray " << k;
    }
    Vec3 p(u(rng), u(rng), u(rng));
    ASSERT_EQ(flat.inside(p), reference.inside(p)) << "point " << k;
    inside += flat.inside(p);
  }
  // The comparison saw crossings and both kinds of membership answer.
  EXPECT_GT(crossings, 100);
  EXPECT_GT(inside, 10);
  EXPECT_LT(inside, 2990);
}

struct OpCase {
  Op op;
  bool inverted_children;
  bool inverted_node;
};

class ManyChildren : public ::testing::TestWithParam<OpCase> {};

TEST_P(ManyChildren, FlatHierarchyMatchesNestedLinearNodes) {
  const OpCase c = GetParam();
  const bool meet = c.op == Op::Intersection;
  const int n = meet ? 12 : 40;
  const double spread = meet ? 0.15 : 4.0;
  auto make = [&](uint32_t seed) {
    return c.op == Op::Difference ? block_then_children(seed, n, c.inverted_children)
                                  : children(seed, n, c.inverted_children, spread);
  };
  for (uint32_t seed : {1u, 2u, 3u}) {
    SolidCsg flat(c.op, make(seed));
    ASSERT_TRUE(flat.uses_hierarchy());
    SolidPtr reference = nested(c.op, make(seed), c.inverted_node);
    if (c.inverted_node) {
      flat.set_inverted(true);
      reference->set_inverted(true);
    }
    expect_same_solid(flat, *reference, seed + 100);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Ops, ManyChildren,
    ::testing::Values(OpCase{Op::Union, false, false}, OpCase{Op::Union, true, false},
                      OpCase{Op::Union, false, true}, OpCase{Op::Merge, false, false},
                      OpCase{Op::Merge, true, false}, OpCase{Op::Merge, true, true},
                      OpCase{Op::Intersection, false, false},
                      OpCase{Op::Intersection, true, false},
                      OpCase{Op::Difference, false, false}, OpCase{Op::Difference, true, false},
                      OpCase{Op::Difference, false, true}));

TEST(ManyChildren, SmallNodesTestEveryChild) {
  SolidCsg small(Op::Union, children(5, int(SolidCsg::kLinearChildren), false));
  EXPECT_FALSE(small.uses_hierarchy());
  SolidCsg large(Op::Union, children(5, int(SolidCsg::kLinearChildren) + 1, false));
  EXPECT_TRUE(large.uses_hierarchy());
}

// Shape::inside_within_bounds: no point outside the padded bounds is inside,
// under rotation and non-uniform scale (what the CSG hierarchy relies on).
TEST(InsideBounds, ClosedShapesAreNeverInsideOutsideTheirBox) {
  std::vector<std::function<std::unique_ptr<Shape>()>> makers = {
      [] { return std::make_unique<Sphere>(Vec3(0.5, 0, 0), 1.0); },
      [] { return std::make_unique<Box>(Vec3(-1, -0.5, -2), Vec3(1, 0.5, 2)); },
      [] { return std::make_unique<Cylinder>(Vec3(0, -1, 0), Vec3(0, 1, 0), 0.7, false); },
      [] { return std::make_unique<Cylinder>(Vec3(0, -1, 0), Vec3(1, 1, 0), 0.7, true); },
      [] { return std::make_unique<Cone>(Vec3(0, -1, 0), 1.0, Vec3(0, 1, 0), 0.2, true); },
      [] { return std::make_unique<Torus>(1.0, 0.3); },
      [] { return std::make_unique<Superellipsoid>(0.3, 0.6); },
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  Transform t = Transform::scale({1.0, 2.5, 0.4}).then(Transform::rotate({30, 40, 50}));
  for (size_t m = 0; m < makers.size(); ++m) {
    SolidLeaf leaf(makers[m](), t);
    ASSERT_TRUE(leaf.shape().inside_within_bounds()) << m;
    Bounds box = leaf.inside_bounds();
    ASSERT_TRUE(box.finite()) << m;
    int outside = 0, inside = 0;
    for (int k = 0; k < 20000; ++k) {
      Vec3 p(u(rng), u(rng) * 2.0, u(rng));
      bool in_box = p.x >= box.lo.x && p.x <= box.hi.x && p.y >= box.lo.y && p.y <= box.hi.y &&
                    p.z >= box.lo.z && p.z <= box.hi.z;
      if (leaf.inside(p)) {
        ++inside;
        ASSERT_TRUE(in_box) << "shape " << m << " point " << p.x << " " << p.y << " " << p.z;
      } else if (!in_box) {
        ++outside;
      }
    }
    EXPECT_GT(inside, 50) << m;
    EXPECT_GT(outside, 50) << m;
  }
  // A disc's inside is a half-space: it promises no box.
  SolidLeaf disc(std::make_unique<Disc>(Vec3(0), Vec3(0, 1, 0), 1.0, 0.0), Transform());
  EXPECT_FALSE(disc.inside_bounds().finite());
}

}  // namespace
}  // namespace lucent
