// The path tracer's film loop (see path_render.h).
#include "core/render/path_render.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include "core/render/aov.h"
#include "core/render/camera.h"

namespace lucent {

namespace {

bool cancelled(const RenderSettings& s) { return s.cancel && s.cancel->load(std::memory_order_relaxed); }

// Pass sizes: 1, 1, 2, 4, ... (progressive) or everything at once.
std::vector<int> pass_sizes(int spp, bool progressive) {
  std::vector<int> passes;
  if (!progressive) return {spp};
  int done = 0, next = 1;
  while (done < spp) {
    int n = std::min(next, spp - done);
    passes.push_back(n);
    done += n;
    if (passes.size() > 1) next *= 2;
  }
  return passes;
}

}  // namespace

Film render_path(const Scene& scene, const RenderSettings& settings, int threads, RenderStats& stats,
                 const CameraDesc* camera_desc) {
  const int w = settings.width, h = settings.height;
  Camera camera(camera_desc ? *camera_desc : scene.camera(), w, h);
  PathIntegrator integrator(scene, settings.path);
  AovAccumulator aovs(settings.aovs, w, h);
  std::vector<glm::dvec4> sum(size_t(w) * size_t(h), glm::dvec4(0.0));
  Film film(w, h);
  RayCounters totals;
  std::mutex merge;
  std::atomic<uint64_t> bad_samples{0};
  int done = 0;
  tbb::task_arena arena(threads);
  for (int n : pass_sizes(settings.spp, settings.progressive)) {
    if (cancelled(settings)) break;
    const int first = done;
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range2d<int>(0, h, 16, 0, w, 16), [&](const tbb::blocked_range2d<int>& r) {
        if (cancelled(settings)) return;
        RayCounters counters;
        for (int y = r.rows().begin(); y < r.rows().end(); ++y)
          for (int x = r.cols().begin(); x < r.cols().end(); ++x) {
            if (cancelled(settings)) return;  // the pass is dropped anyway
            glm::dvec4 acc(0.0);
            for (int s = first; s < first + n; ++s) {
              PixelSequence seq(settings.seed, x, y, uint32_t(s));
              Vec2 jitter = seq.next_2d();
              // The lens takes two more dimensions only when there is one,
              // so pinhole renders keep their sample sequence.
              Vec2 lens = camera.thin_lens() ? seq.next_2d() : Vec2(0.5, 0.5);
              float alpha;
              FirstHit first;
              Ray ray = camera.ray(x + jitter.x, y + jitter.y, lens);
              Color l = integrator.li(ray, seq, counters, alpha, camera.tmax(ray), aovs.active() ? &first : nullptr);
              if (!is_finite(l) || !std::isfinite(alpha)) {
                bad_samples.fetch_add(1, std::memory_order_relaxed);  // dropped, counted
                continue;
              }
              acc += glm::dvec4(l, double(alpha));
              if (aovs.active()) aovs.add(x, y, first, camera);
            }
            sum[size_t(y) * size_t(w) + size_t(x)] += acc;
          }
        std::lock_guard<std::mutex> lock(merge);
        totals += counters;
      });
    });
    if (cancelled(settings)) break;  // a half-finished pass is not shown
    done += n;
    double inv = 1.0 / done;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) film.set(x, y, glm::vec4(sum[size_t(y) * size_t(w) + size_t(x)] * inv));
    if (settings.on_pass) settings.on_pass(film, done);
    if (settings.progress) settings.progress(double(done) / settings.spp);
  }
  aovs.write();
  stats.camera_rays = totals.camera;
  stats.reflected_rays = totals.reflected;
  stats.refracted_rays = totals.refracted;
  stats.shadow_rays = totals.shadow;
  stats.path_spp = done;
  stats.bad_samples = bad_samples.load();
  stats.cancelled = done < settings.spp;
  return film;
}

}  // namespace lucent
