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

// An inside box widened by a relative 1e-6 (Shape::inside_within_bounds'
// promise), so shapes whose inside test has a tolerance stay within it.
Bounds padded_inside(const Bounds& b) {
  if (b.empty() || !b.finite()) return b;
  Vec3 mag = glm::max(glm::abs(b.lo), glm::abs(b.hi));
  double pad = 1e-6 * std::max(max_component(b.hi - b.lo), max_component(mag)) + 1e-300;
  return {b.lo - Vec3(pad), b.hi + Vec3(pad)};
}

// A child's inside box as its parent sees it: infinite when the child is
// inverted (its inside is then everything outside its region).
Bounds effective_inside(const Solid& c) {
  return c.inverted() ? Bounds::infinite() : c.inside_bounds();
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
  if (op_ == Op::Union || op_ == Op::Merge) {
    for (const auto& c : children_) inside_bounds_.extend(effective_inside(*c));
  } else {
    inside_bounds_ = Bounds::infinite();
    for (const auto& c : children_) inside_bounds_ = inside_bounds_.intersected(effective_inside(*c));
    if (inside_bounds_.empty()) inside_bounds_ = Bounds{};
  }
  if (children_.size() > kLinearChildren) build_hierarchies();
}

// Membership for many children. A child j with an inside box B_j (its own
// region, before its inversion) answers inside(p) = inverted_j for every p
// outside B_j. A union or merge asks "does some child hold p?": a plain child
// can only say yes inside its box, so only those whose box holds p are asked
// (point queries); an inverted one says yes everywhere outside its box, so it
// is scanned. An intersection asks "does every child hold p?": a plain child
// says no outside its box (scanned), an inverted one yes (point queries).
void SolidCsg::build_hierarchies() {
  const bool any = op_ == Op::Union || op_ == Op::Merge;
  std::vector<Bounds> queried(children_.size());  // empty: not in the point hierarchy
  child_inside_boxes_.resize(children_.size());
  for (uint32_t j = 0; j < children_.size(); ++j) {
    const Solid& c = *children_[j];
    Bounds box = padded_inside(c.inside_bounds());
    child_inside_boxes_[j] = box;
    if (!box.finite()) {
      asked_.push_back(j);
    } else if (c.inverted() == any) {
      scanned_.push_back(j);
    } else if (!box.empty()) {
      queried[j] = box;
    }
    // A plain child of a union with an empty inside box is never inside; an
    // inverted child of an intersection with one always is: neither is asked.
  }
  ray_boxes_ = BoxHierarchy(child_bounds_);
  inside_boxes_ = BoxHierarchy(queried);
}

bool SolidCsg::any_child_inside(const Vec3& p, size_t skip) const {
  if (!uses_hierarchy()) {
    for (size_t j = 0; j < children_.size(); ++j)
      if (j != skip && children_[j]->inside(p)) return true;
    return false;
  }
  for (uint32_t j : scanned_)  // inverted: inside wherever their box does not hold p
    if (j != skip && (!child_inside_boxes_[j].contains(p) || children_[j]->inside(p)))
      return true;
  for (uint32_t j : asked_)
    if (j != skip && children_[j]->inside(p)) return true;
  // A stack per thread: a child's inside() may query a nested node's hierarchy.
  thread_local std::vector<uint32_t> found;
  const size_t start = found.size();
  inside_boxes_.point_query(p, found);
  bool in = false;
  for (size_t k = start; k < found.size() && !in; ++k)
    in = found[k] != skip && children_[found[k]]->inside(p);
  found.resize(start);
  return in;
}

bool SolidCsg::all_children_inside(const Vec3& p, size_t skip) const {
  if (!uses_hierarchy()) {
    for (size_t j = 0; j < children_.size(); ++j)
      if (j != skip && !children_[j]->inside(p)) return false;
    return true;
  }
  for (uint32_t j : scanned_)  // plain: outside wherever their box does not hold p
    if (j != skip && (!child_inside_boxes_[j].contains(p) || !children_[j]->inside(p)))
      return false;
  for (uint32_t j : asked_)
    if (j != skip && !children_[j]->inside(p)) return false;
  thread_local std::vector<uint32_t> found;
  const size_t start = found.size();
  inside_boxes_.point_query(p, found);
  bool in = true;
  for (size_t k = start; k < found.size() && in; ++k)
    in = found[k] == skip || children_[found[k]]->inside(p);
  found.resize(start);
  return in;
}

Bounds SolidCsg::bounds() const {
  return inverted_ ? Bounds::infinite() : bounds_;
}

bool SolidCsg::inside(const Vec3& p) const {
  const size_t none = children_.size();
  bool in = op_ == Op::Union || op_ == Op::Merge ? any_child_inside(p, none)
                                                 : all_children_inside(p, none);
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
  // No shortcut through the children's surface bounds: they bound a surface,
  // not always its inside (a disc's inside is a whole half-space); only
  // inside boxes (Solid::inside_bounds) may skip a child. The filter matches
  // the op's membership: OutsideOthers for unions and merges, InsideOthers for
  // intersections and differences.
  if (f == Filter::OutsideOthers) return !any_child_inside(p, child);
  return all_children_inside(p, child);
}

void SolidCsg::intersect_all(const Ray& ray, double tmin, double tmax, SurfaceHits& out) const {
  const Filter f = filter();
  // Each child appends to `out`; its new crossings are filtered in place, so
  // nothing beyond `out` itself is needed, whatever the nesting depth.
  const size_t start = out.size();
  // The children whose bounds the ray meets, in order (all of them, to be
  // culled one by one below, for a node without a hierarchy).
  thread_local std::vector<uint32_t> met;
  const size_t met_start = met.size();
  const bool listed = uses_hierarchy();
  if (listed) ray_boxes_.ray_query(ray, tmin, tmax, met);
  const size_t count = listed ? met.size() - met_start : children_.size();
  for (size_t k = 0; k < count; ++k) {
    const size_t i = listed ? met[met_start + k] : k;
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
  met.resize(met_start);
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
  thread_local std::vector<uint32_t> met;  // as in intersect_all
  const size_t met_start = met.size();
  const bool listed = uses_hierarchy();
  if (listed) ray_boxes_.ray_query(ray, tmin, tmax, met);
  const size_t count = listed ? met.size() - met_start : children_.size();
  bool found = false;
  double best = tmax;
  for (size_t k = 0; k < count; ++k) {
    const size_t i = listed ? met[met_start + k] : k;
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
  met.resize(met_start);
  if (found && inverted_) out.flip = !out.flip;
  return found;
}

}  // namespace lucent
