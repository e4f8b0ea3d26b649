// Auxiliary passes of the first camera hit (see aov.h).
#include "core/render/aov.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/render/path_material.h"

namespace lucent {

AovAccumulator::AovAccumulator(AovBuffers* out, int width, int height)
    : out_(out),
      width_(width),
      height_(height),
      active_(out && (out->want_depth || out->want_normal || out->want_albedo)) {
  if (active_) sums_.assign(size_t(width) * size_t(height), Sum{});
}

void AovAccumulator::add(int x, int y, const FirstHit& first, const Camera& camera) {
  Sum& s = sums_[size_t(y) * size_t(width_) + size_t(x)];
  ++s.samples;
  if (!first.hit) return;
  ++s.hits;
  s.depth += glm::dot(first.point - camera.location(), camera.forward());
  for (int k = 0; k < 3; ++k) {
    s.normal[k] += first.normal[k];
    s.albedo[k] += first.albedo[k];
  }
}

void AovAccumulator::write() const {
  if (!active_) return;
  const size_t n = sums_.size();
  if (out_->want_depth) out_->depth.assign(n, kAovNoDepth);
  if (out_->want_normal) out_->normal.assign(3 * n, 0.0f);
  if (out_->want_albedo) out_->albedo.assign(3 * n, 0.0f);
  for (size_t i = 0; i < n; ++i) {
    const Sum& s = sums_[i];
    if (s.hits == 0) continue;
    if (out_->want_depth) out_->depth[i] = float(s.depth / s.hits);
    double inv = 1.0 / s.samples;
    for (int k = 0; k < 3; ++k) {
      if (out_->want_normal) out_->normal[3 * i + size_t(k)] = float(s.normal[k] * inv);
      if (out_->want_albedo) out_->albedo[3 * i + size_t(k)] = float(s.albedo[k] * inv);
    }
  }
}

namespace {

Color pov_albedo(const Scene& scene, const SurfacePoint& sp) {
  if (!sp.material) return Color(0.0);
  if (sp.material->pbr) return shade_pbr(scene, *sp.material->pbr, sp).bsdf.base_color;
  const TextureNode& tex = sp.material->texture;
  const TextureLayer* layer = sp.material->single();
  if (!layer && !tex.layers().empty()) layer = &tex.layers().front();
  return layer ? layer->pigment.eval(sp.point).rgb : Color(0.0);
}

}  // namespace

void whitted_aovs(const Scene& scene, const Camera& camera, int width, int height, int threads,
                  AovBuffers& out) {
  AovAccumulator acc(&out, width, height);
  if (!acc.active()) return;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& r) {
      for (int y = r.begin(); y < r.end(); ++y)
        for (int x = 0; x < width; ++x) {
          Ray ray = camera.ray(x + 0.5, y + 0.5);
          FirstHit first;
          AccelHit hit;
          if (scene.intersect(ray, camera.tmax(ray), RayKind::Camera, hit)) {
            SurfacePoint sp = scene.surface(ray, hit);
            first.hit = true;
            first.point = sp.point;
            first.normal = glm::dot(sp.normal, ray.direction) > 0.0 ? -sp.normal : sp.normal;
            first.albedo = pov_albedo(scene, sp);
          }
          acc.add(x, y, first, camera);
        }
    });
  });
  acc.write();
}

}  // namespace lucent
