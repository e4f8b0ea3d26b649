// Solid: a world-space tree of placed shapes and POV-Ray CSG operations
// (union, merge, intersection, difference, inverse). It answers every surface
// crossing along a ray, a membership test, and world bounds; the normal and
// uv of the winning crossing come afterwards, from the leaf that made it.
//
// Semantics are POV-Ray 3.7's (source/backend/shape/csg.cpp):
// - union keeps every child's crossings, internal surfaces included;
// - merge keeps a child's crossing only when no other child contains it;
// - intersection keeps a child's crossing only when every other child
//   contains it;
// - difference A - B - C is the intersection of A, inverse B and inverse C:
//   the subtracted children are stored inverted, so their crossings inside A
//   survive with flipped normals;
// - inverse flips membership and every normal below it. POV-Ray implements an
//   inverted CSG by inverting its children and swapping union/merge with
//   intersection; the kept crossings are therefore those of merge for an
//   inverted union or merge, and those of intersection for an inverted
//   intersection or difference (an inverted union loses its internal surfaces).
//
// Membership at a crossing point is tested, as in POV-Ray, at the computed
// point with no tolerance, by the other children's own inside(): each shape's
// rule for a point exactly on its surface decides (in POV-Ray box and torus
// count their surface as inside, sphere does not, a triangle has no inside),
// and an inverted leaf answers !inside. Coincident surfaces therefore behave as in POV-Ray (merged
// coincident faces drop out, differenced coincident faces flicker).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/geometry/box_hierarchy.h"
#include "core/geometry/shape.h"
#include "core/math/bounds.h"
#include "core/math/ray.h"
#include "core/math/transform.h"
#include "core/math/types.h"

namespace lucent {

class SolidLeaf;

// One crossing of a world ray with a solid's surface.
struct SurfaceHit {
  double t = 0.0;                   // world-ray parameter
  const SolidLeaf* leaf = nullptr;  // the placed shape that was crossed
  LocalCrossing local;              // the shape's own crossing record (face, u, v)
  bool flip = false;                // reverse the shape's normal: an odd number of inversions
};
using SurfaceHits = std::vector<SurfaceHit>;

// Abstract node, in world space.
class Solid {
 public:
  virtual ~Solid() = default;

  // Appends every crossing with tmin < t < tmax of the world ray, sorted by t,
  // after what `out` already holds (which it leaves alone). Allocates nothing
  // once `out` (and each thread's scratch buffer for shape crossings) has
  // grown to the needed capacity.
  virtual void intersect_all(const Ray& ray, double tmin, double tmax, SurfaceHits& out) const = 0;
  // The first crossing intersect_all would give (the nearest; among equal t,
  // the one it lists first), without collecting the others where a node can
  // avoid it. The default collects them into a per-thread stack.
  virtual bool intersect_nearest(const Ray& ray, double tmin, double tmax, SurfaceHit& out) const;
  // Membership, honouring inverse.
  virtual bool inside(const Vec3& p) const = 0;
  // World bounds; infinite when unbounded (an inverted solid, a plane), empty
  // when the solid is (an intersection of disjoint children).
  virtual Bounds bounds() const = 0;
  // A box outside which inside() is false when this node is not inverted
  // (the region this node's own inverse would flip); infinite when no such
  // box is known (a disc's inside is a half-space). CSG nodes with many
  // children answer membership from it without asking every child.
  virtual Bounds inside_bounds() const { return Bounds::infinite(); }

  // POV-Ray `inverse`: flips inside() and the normals.
  bool inverted() const { return inverted_; }
  void set_inverted(bool inverted) { inverted_ = inverted; }

 protected:
  bool inverted_ = false;
};

// One Shape placed in the world by a local-to-world transform. The world ray
// goes into local space with its direction not renormalised, so t is shared.
class SolidLeaf final : public Solid {
 public:
  // `material` and `object` are opaque ids for the caller (a material index,
  // the index of the top-level object the leaf belongs to). Throws Error for a
  // null shape.
  SolidLeaf(std::unique_ptr<Shape> shape, const Transform& to_world, int material = -1,
            int object = -1);

  void intersect_all(const Ray& ray, double tmin, double tmax, SurfaceHits& out) const override;
  bool intersect_nearest(const Ray& ray, double tmin, double tmax, SurfaceHit& out) const override;
  bool inside(const Vec3& p) const override;
  Bounds bounds() const override;
  Bounds inside_bounds() const override;
  // The shape's own crossings with tmin < t < tmax, sorted (what
  // intersect_all wraps into SurfaceHits), replacing what `out` held.
  void local_crossings(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
    out.clear();
    shape_->intersect_all(identity_ ? ray : to_world_.inverse_ray(ray), tmin, tmax, out);
  }

  // Second phase, for the winning hit only (hit.leaf == this):
  // unit normal, outward of the resulting solid (hit.flip applied), through
  // the inverse transpose of the transform.
  Vec3 world_normal(const Vec3& world_point, const SurfaceHit& hit) const;
  // The shape's uv at the point.
  Vec2 uv(const Vec3& world_point, const SurfaceHit& hit) const;
  // The point in the shape's local space (for textures in object space).
  Vec3 local_point(const Vec3& world_point) const;

  int material() const { return material_; }
  int object() const { return object_; }
  const Shape& shape() const { return *shape_; }
  const Transform& transform() const { return to_world_; }

 private:
  std::unique_ptr<Shape> shape_;
  Transform to_world_;
  Bounds world_bounds_;  // of the shape, ignoring inverse
  int material_;
  int object_;
  bool identity_;
};

// Union, Merge, Intersection, Difference of its children (POV-Ray expects two
// or more; one is accepted and passes its child through).
class SolidCsg final : public Solid {
 public:
  enum class Op { Union, Merge, Intersection, Difference };

  // For Difference, children[1..] are set inverted (toggled) here, as POV-Ray's
  // parser does, and the node then acts as an intersection. Throws Error when
  // there are no children or one is null.
  SolidCsg(Op op, std::vector<std::unique_ptr<Solid>> children);

  void intersect_all(const Ray& ray, double tmin, double tmax, SurfaceHits& out) const override;
  bool intersect_nearest(const Ray& ray, double tmin, double tmax, SurfaceHit& out) const override;
  bool inside(const Vec3& p) const override;
  // Union, merge: the union of the children's bounds. Intersection: their
  // intersection. Difference: the first child's (the subtracted ones are
  // inverted, hence infinite). Inverted: infinite. Empty when the children's
  // bounds are disjoint in an intersection.
  Bounds bounds() const override;
  Bounds inside_bounds() const override { return inside_bounds_; }

  Op op() const { return op_; }
  const std::vector<std::unique_ptr<Solid>>& children() const { return children_; }
  // True when the node finds its children through box hierarchies (more than
  // kLinearChildren children) rather than by testing each one.
  bool uses_hierarchy() const { return !ray_boxes_.empty(); }
  static constexpr size_t kLinearChildren = 8;

 private:
  enum class Filter { KeepAll, OutsideOthers, InsideOthers };
  Filter filter() const;
  bool keep(size_t child, const Vec3& p, Filter f) const;
  // Whether some child other than `skip` contains p (union, merge), or every
  // one does (intersection, difference), asking only the children whose
  // inside box holds p when the node has a hierarchy.
  bool any_child_inside(const Vec3& p, size_t skip) const;
  bool all_children_inside(const Vec3& p, size_t skip) const;
  void build_hierarchies();

  Op op_;
  std::vector<std::unique_ptr<Solid>> children_;
  std::vector<Bounds> child_bounds_;  // cached, padded, for ray culling
  std::vector<const SolidLeaf*> leaf_children_;  // per child: itself when a leaf, else null
  Bounds bounds_;                     // ignoring this node's own inverse
  Bounds inside_bounds_;              // ignoring this node's own inverse
  // With more than kLinearChildren children: the children by their padded
  // bounds (rays), and membership split three ways. Children whose inside
  // box decides them everywhere outside it in the sense that matters for
  // this op are found by point queries (`inside_boxes_`); those whose box
  // decides the other way are scanned (`scanned_`, a box test first); those
  // without an inside box are always asked (`asked_`).
  BoxHierarchy ray_boxes_;
  BoxHierarchy inside_boxes_;
  std::vector<Bounds> child_inside_boxes_;  // padded; infinite when unknown
  std::vector<uint32_t> scanned_, asked_;
};

// POV-Ray `clipped_by { objects }`: the child's surface where it lies inside
// every clipping solid (tested at the crossing point, no tolerance, as
// POV-Ray's Point_In_Clip); nothing closes the cut. Membership is the child's
// and every clip's (POV-Ray's Inside_Object). Inverting it inverts the child
// only, as POV-Ray's Invert does: the clip still limits the surface.
class SolidClipped final : public Solid {
 public:
  // Throws Error for a null child or clip, or no clips.
  SolidClipped(std::unique_ptr<Solid> child, std::vector<std::unique_ptr<Solid>> clips);

  void intersect_all(const Ray& ray, double tmin, double tmax, SurfaceHits& out) const override;
  bool inside(const Vec3& p) const override;
  // The child's bounds (infinite when inverted) cut down by each clip's.
  Bounds bounds() const override;

  const Solid& child() const { return *child_; }

 private:
  bool in_clips(const Vec3& p) const;

  std::unique_ptr<Solid> child_;
  std::vector<std::unique_ptr<Solid>> clips_;
  Bounds clip_bounds_;
};

// An interval of the ray parameter along which the point is inside a solid.
struct Span {
  double t0;
  double t1;
};

// The maximal intervals within [tmin, tmax] where ray.at(t) is inside `s`, in
// increasing order: membership is sampled between consecutive crossings, so
// internal surfaces (a union's) split nothing. For tests and tools; allocates.
std::vector<Span> solid_spans(const Solid& s, const Ray& ray, double tmin, double tmax);

// True when the ray's segment tmin..tmax meets the closed box b: never for an
// empty box; axes with an infinite extent on both sides always pass.
// (Inline: every CSG child and every small-scene object is culled by it.)
inline bool ray_meets_bounds(const Bounds& b, const Ray& ray, double tmin, double tmax) {
  if (b.empty()) return false;
  double t0 = tmin, t1 = tmax;
  for (int a = 0; a < 3; ++a) {
    double lo = b.lo[a], hi = b.hi[a];
    if (lo == -kInfinity && hi == kInfinity) continue;
    double o = ray.origin[a], d = ray.direction[a];
    if (d == 0.0) {
      if (o < lo || o > hi) return false;
      continue;
    }
    double inv = 1.0 / d;
    double n = (lo - o) * inv, f = (hi - o) * inv;
    if (n > f) std::swap(n, f);
    t0 = std::max(t0, n);
    t1 = std::min(t1, f);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace lucent
