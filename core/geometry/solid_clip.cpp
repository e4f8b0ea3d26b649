// SolidClipped: POV-Ray's clipped_by, a child solid's crossings filtered by
// membership in the clipping solids; see solid.h.
#include <algorithm>
#include <cstddef>
#include <utility>

#include "core/base/error.h"
#include "core/geometry/solid.h"

namespace lucent {

SolidClipped::SolidClipped(std::unique_ptr<Solid> child, std::vector<std::unique_ptr<Solid>> clips)
    : child_(std::move(child)), clips_(std::move(clips)) {
  if (!child_) throw Error("clipped_by: the clipped solid is null");
  if (clips_.empty()) throw Error("clipped_by needs at least one object");
  clip_bounds_ = Bounds::infinite();
  for (const auto& c : clips_) {
    if (!c) throw Error("clipped_by: a clipping solid is null");
    clip_bounds_ = clip_bounds_.intersected(c->bounds());
  }
  if (clip_bounds_.empty()) clip_bounds_ = Bounds{};
}

bool SolidClipped::in_clips(const Vec3& p) const {
  return std::all_of(clips_.begin(), clips_.end(),
                     [&](const std::unique_ptr<Solid>& c) { return c->inside(p); });
}

void SolidClipped::intersect_all(const Ray& ray, double tmin, double tmax, SurfaceHits& out) const {
  const size_t first = out.size();
  child_->intersect_all(ray, tmin, tmax, out);
  size_t write = first;
  for (size_t r = first; r < out.size(); ++r) {
    if (!in_clips(ray.at(out[r].t))) continue;
    out[write] = out[r];
    if (inverted_) out[write].flip = !out[write].flip;
    ++write;
  }
  out.erase(out.begin() + static_cast<std::ptrdiff_t>(write), out.end());
}

bool SolidClipped::inside(const Vec3& p) const {
  return in_clips(p) && (child_->inside(p) != inverted_);
}

Bounds SolidClipped::bounds() const {
  Bounds b = inverted_ ? Bounds::infinite() : child_->bounds();
  b = b.intersected(clip_bounds_);
  return b.empty() ? Bounds{} : b;
}

}  // namespace lucent
