// SolidLeaf (one placed shape), the ray-versus-bounds cull shared by the CSG
// nodes, and solid_spans; see solid.h.
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/base/error.h"
#include "core/geometry/solid.h"

namespace lucent {

// ---- Solid ----------------------------------------------------------------

bool Solid::intersect_nearest(const Ray& ray, double tmin, double tmax, SurfaceHit& out) const {
  // Used as a stack: a nested call appends above this one's crossings and
  // trims back to its own start before returning.
  thread_local SurfaceHits stack;
  const size_t start = stack.size();
  intersect_all(ray, tmin, tmax, stack);
  bool found = stack.size() > start;
  if (found) out = stack[start];
  stack.resize(start);
  return found;
}

// ---- SolidLeaf ------------------------------------------------------------

SolidLeaf::SolidLeaf(std::unique_ptr<Shape> shape, const Transform& to_world, int material,
                     int object)
    : shape_(std::move(shape)),
      to_world_(to_world),
      material_(material),
      object_(object),
      identity_(to_world.is_identity()) {
  if (!shape_) throw Error("SolidLeaf needs a shape");
  world_bounds_ = to_world_.bounds(shape_->bounds());
}

void SolidLeaf::intersect_all(const Ray& ray, double tmin, double tmax, SurfaceHits& out) const {
  // Reused per thread: the shape call below never re-enters a Solid, so one
  // buffer per thread is enough and the hot path allocates nothing.
  thread_local LocalCrossings scratch;
  local_crossings(ray, tmin, tmax, scratch);
  for (const LocalCrossing& c : scratch) out.push_back({c.t, this, c, inverted_});
}

bool SolidLeaf::intersect_nearest(const Ray& ray, double tmin, double tmax,
                                  SurfaceHit& out) const {
  thread_local LocalCrossings scratch;
  local_crossings(ray, tmin, tmax, scratch);
  if (scratch.empty()) return false;
  out = {scratch.front().t, this, scratch.front(), inverted_};
  return true;
}

Bounds SolidLeaf::inside_bounds() const {
  if (!shape_->inside_within_bounds() || !world_bounds_.finite()) return Bounds::infinite();
  return world_bounds_;
}

bool SolidLeaf::inside(const Vec3& p) const {
  bool in = shape_->inside(identity_ ? p : to_world_.inverse_point(p));
  return in != inverted_;
}

Bounds SolidLeaf::bounds() const {
  return inverted_ ? Bounds::infinite() : world_bounds_;
}

Vec3 SolidLeaf::local_point(const Vec3& world_point) const {
  return identity_ ? world_point : to_world_.inverse_point(world_point);
}

Vec3 SolidLeaf::world_normal(const Vec3& world_point, const SurfaceHit& hit) const {
  Vec3 n = shape_->normal(local_point(world_point), hit.local);
  if (!identity_) n = to_world_.normal(n);
  double len = glm::length(n);
  if (len > 0.0) n /= len;
  return hit.flip ? -n : n;
}

Vec2 SolidLeaf::uv(const Vec3& world_point, const SurfaceHit& hit) const {
  return shape_->uv(local_point(world_point), hit.local);
}

// ---- Bounds culling -------------------------------------------------------

// ---- Spans ----------------------------------------------------------------

namespace {

// A parameter strictly between a and b (a < b), for sampling membership;
// either end may be infinite.
double between(double a, double b) {
  bool fa = std::isfinite(a), fb = std::isfinite(b);
  if (fa && fb) return a + 0.5 * (b - a);
  if (fa) return a + std::max(1.0, std::abs(a));
  if (fb) return b - std::max(1.0, std::abs(b));
  return 0.0;
}

}  // namespace

std::vector<Span> solid_spans(const Solid& s, const Ray& ray, double tmin, double tmax) {
  std::vector<Span> spans;
  if (!(tmin < tmax)) return spans;
  SurfaceHits hits;
  s.intersect_all(ray, tmin, tmax, hits);
  std::vector<double> cuts;
  cuts.reserve(hits.size() + 2);
  cuts.push_back(tmin);
  for (const SurfaceHit& h : hits) cuts.push_back(h.t);
  cuts.push_back(tmax);
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    double a = cuts[i], b = cuts[i + 1];
    if (!(b > a)) continue;  // coincident crossings
    if (!s.inside(ray.at(between(a, b)))) continue;
    if (!spans.empty() && spans.back().t1 == a) {
      spans.back().t1 = b;  // an internal surface: the solid goes on
    } else {
      spans.push_back({a, b});
    }
  }
  return spans;
}

}  // namespace lucent
