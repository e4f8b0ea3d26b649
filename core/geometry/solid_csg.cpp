// SolidCsg: POV-Ray's union, merge, intersection and difference over Solid
// children, crossing filters and membership; see solid.h for the semantics.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "core/base/error.h"
#include "core/geometry/solid.h"

namespace lucent {

namespace {

// Bounds widened by a relative hair, so that culling never drops a crossing
// that lies on the bounds themselves (a box's face, a flat triangle's plane)
// through rounding in the slab test. Infinite and empty bounds are unchanged.
Bounds padded(const Bounds& b) {
  if (b.empty() || !b.finite()) return b;
  Vec3 size = b.hi - b.lo;
  Vec3 mag = glm::max(glm::abs(b.lo), glm::abs(b.hi));
  double pad = 1e-9 * std::max(max_component(size), max_component(mag)) + 1e-300;
  return {b.lo - Vec3(pad), b.hi + Vec3(pad)};
}

}  // namespace

SolidCsg::SolidCsg(Op op, std::vector<std::unique_ptr<Solid>> children)
    : op_(op), children_(std::move(children)) {
  if (children_.empty()) throw Error("CSG needs at least one child");
  for (const auto& c : children_) {
    if (!c) throw Error("CSG child is null");
  }
  // POV-Ray parses difference { A B C } as intersection { A inverse B inverse C }.
  if (op_ == Op::Difference) {
    for (size_t i = 1; i < children_.size(); ++i) {
      children_[i]->set_inverted(!children_[i]->inverted());
    }
  }
  child_bounds_.reserve(children_.size());
  for (const auto& c : children_) child_bounds_.push_back(padded(c->bounds()));
  for (const auto& c : children_) leaf_children_.push_back(dynamic_cast<const SolidLeaf*>(c.get()));

  if (op_ == Op::Union || op_ == Op::Merge) {
    for (const auto& c : children_) bounds_.extend(c->bounds());
  } else {
    // Intersection: the common part. Difference: the first child's, as the
    // subtracted children are inverted (infinite); one the caller had already
    // inverted is now plain and limits the result too.
    bounds_ = Bounds::infinite();
    for (const auto& c : children_) bounds_ = bounds_.intersected(c->bounds());
    if (bounds_.empty()) bounds_ = Bounds{};
  }
}

Bounds SolidCsg::bounds() const {
  return inverted_ ? Bounds::infinite() : bounds_;
}

bool SolidCsg::inside(const Vec3& p) const {
  bool in;
  if (op_ == Op::Union || op_ == Op::Merge) {
    in = std::any_of(children_.begin(), children_.end(),
                     [&](const std::unique_ptr<Solid>& c) { return c->inside(p); });
  } else {
    in = std::all_of(children_.begin(), children_.end(),
                     [&](const std::unique_ptr<Solid>& c) { return c->inside(p); });
  }
  return in != inverted_;
}

// Which crossings survive. An inverted node behaves as POV-Ray's morphed one:
// an inverted union or merge is an intersection of inverted children (a
// crossing survives outside every other child), an inverted intersection is a
// merge of inverted children (a crossing survives inside every other child).
SolidCsg::Filter SolidCsg::filter() const {
  switch (op_) {
    case Op::Union:
      return inverted_ ? Filter::OutsideOthers : Filter::KeepAll;
    case Op::Merge:
      return Filter::OutsideOthers;
    case Op::Intersection:
    case Op::Difference:
      break;
  }
  return Filter::InsideOthers;
}

bool SolidCsg::keep(size_t child, const Vec3& p, Filter f) const {
  for (size_t j = 0; j < children_.size(); ++j) {
    if (j == child) continue;
    // No shortcut through the child's bounds: they bound its surface, not
    // always its inside (a disc's inside is a whole half-space).
    bool in = children_[j]->inside(p);
    if (f == Filter::OutsideOthers && in) return false;
    if (f == Filter::InsideOthers && !in) return false;
  }
  return true;
}

void SolidCsg::intersect_all(const Ray& ray, double tmin, double tmax, SurfaceHits& out) const {
  const Filter f = filter();
  // Each child appends to `out`; its new crossings are filtered in place, so
  // nothing beyond `out` itself is needed, whatever the nesting depth.
  const size_t start = out.size();
  for (size_t i = 0; i < children_.size(); ++i) {
    // A child's crossings lie within its bounds (as POV-Ray's Ray_In_Bound).
    if (!ray_meets_bounds(child_bounds_[i], ray, tmin, tmax)) continue;
    const size_t first = out.size();
    children_[i]->intersect_all(ray, tmin, tmax, out);
    if (f == Filter::KeepAll || children_.size() == 1) continue;
    size_t write = first;
    for (size_t r = first; r < out.size(); ++r) {
      if (keep(i, ray.at(out[r].t), f)) out[write++] = out[r];
    }
    out.erase(out.begin() + static_cast<std::ptrdiff_t>(write), out.end());
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(start), out.end(),
            [](const SurfaceHit& a, const SurfaceHit& b) { return a.t < b.t; });
  if (inverted_) {
    for (size_t r = start; r < out.size(); ++r) out[r].flip = !out[r].flip;
  }
}

bool SolidCsg::intersect_nearest(const Ray& ray, double tmin, double tmax,
                                 SurfaceHit& out) const {
  const Filter f = filter();
  const bool filtered = f != Filter::KeepAll && children_.size() > 1;
  // The children's crossings, for the filtered case, above whatever an
  // enclosing call holds (see Solid::intersect_nearest).
  thread_local SurfaceHits stack;
  bool found = false;
  double best = tmax;
  for (size_t i = 0; i < children_.size(); ++i) {
    if (!ray_meets_bounds(child_bounds_[i], ray, tmin, best)) continue;
    if (!filtered) {
      // Strictly nearer than an earlier child's: a tie goes to the earlier
      // one, as in intersect_all's (stable for small lists) sort.
      // (The child searches the full range: an iterative root finder may
      // answer differently for a narrower one.)
      SurfaceHit h;
      if (children_[i]->intersect_nearest(ray, tmin, tmax, h) && h.t < best) {
        out = h;
        best = h.t;
        found = true;
      }
      continue;
    }
    if (const SolidLeaf* leaf = leaf_children_[i]) {
      // A single shape: its crossings straight from the shape, wrapped into a
      // SurfaceHit only when kept (as SolidLeaf::intersect_all wraps them).
      // The scratch is free again before keep(), which only asks inside().
      thread_local LocalCrossings crossings;
      leaf->local_crossings(ray, tmin, tmax, crossings);
      for (const LocalCrossing& c : crossings) {
        if (!(c.t < best) || !keep(i, ray.at(c.t), f)) continue;
        out = {c.t, leaf, c, leaf->inverted()};
        best = c.t;
        found = true;
      }
      continue;
    }
    const size_t start = stack.size();
    children_[i]->intersect_all(ray, tmin, tmax, stack);
    for (size_t r = start; r < stack.size(); ++r) {
      if (!(stack[r].t < best)) continue;
      if (!keep(i, ray.at(stack[r].t), f)) continue;
      out = stack[r];
      best = out.t;
      found = true;
    }
    stack.resize(start);
  }
  if (found && inverted_) out.flip = !out.flip;
  return found;
}

}  // namespace lucent
