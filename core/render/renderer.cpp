// render_scene: builds the Scene, then renders POV-Ray-style blocks in
// parallel with TBB. Each block's pixels depend only on the block, so the
// image is identical for any thread count; counters are summed per block.
#include "core/render/renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <mutex>

#include "core/base/error.h"
#include "core/base/limits.h"
#include "core/base/memory_budget.h"
#include "core/render/aov.h"
#include "core/render/camera.h"
#include "core/render/integrator_choice.h"
#include "core/render/path_render.h"
#include "core/render/radiosity_pretrace.h"
#include "core/render/whitted.h"
#include "core/scene/scene.h"

namespace lucent {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void check_settings(const RenderSettings& s) {
  if (s.width < 1 || s.height < 1 || s.width > kMaxImageSide || s.height > kMaxImageSide)
    throw Error("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                " is out of range (1 to " + std::to_string(kMaxImageSide) +
                " per side, kMaxImageSide)");
  uint64_t pixels = uint64_t(s.width) * uint64_t(s.height);
  if (pixels > kMaxImagePixels)
    throw Error("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " is " +
                std::to_string(pixels) + " pixels, more than the limit of " +
                std::to_string(kMaxImagePixels) + " (kMaxImagePixels)");
  // The film and its copy for the output (RGBA floats), against the budget.
  check_memory(pixels, 2 * 4 * sizeof(float),
               "the " + std::to_string(s.width) + "x" + std::to_string(s.height) + " image");
  if (s.aa.depth < 1 || s.aa.depth > 9) throw Error("antialias depth must be 1 to 9");
  if (s.aa.spp < 1 || s.aa.spp > 65536) throw Error("samples per pixel must be 1 to 65536");
  if (s.aa.block_size < 1) throw Error("block size must be positive");
  if (!(s.aa.threshold >= 0.0)) throw Error("antialias threshold must be non-negative");
  if (s.max_depth > 256) throw Error("max depth must be at most 256");
  if (s.threads < 0) throw Error("thread count must be non-negative");
  if (s.spp < 1 || s.spp > (1 << 24)) throw Error("samples per pixel must be 1 to 16777216");
  const PathSettings& p = s.path;
  for (int v : {p.max_bounces, p.max_diffuse, p.max_glossy, p.max_transmission, p.max_transparent,
                p.rr_min_depth})
    if (v < 0 || v > 1024) throw Error("path depth limits must be 0 to 1024");
  if (!(p.clamp_indirect >= 0.0)) throw Error("the indirect clamp must be non-negative (0 = off)");
  if (s.radiosity_samples < 0 || s.radiosity_samples > 65536 || s.radiosity_deeper_samples < 0 ||
      s.radiosity_deeper_samples > 65536)
    throw Error("radiosity samples must be 0 (the default) to 65536");
}

// POV-Ray's working gamma: with assumed_gamma G a working value v stands for
// the linear value v^G (what the sRGB file encoding then sees); in the legacy
// mode working values go to the file as they are, which we express as the
// linear value whose sRGB encoding is v.
void working_to_linear(const GlobalSettings& g, Film& film) {
  if (!g.gamma_off && std::fabs(g.assumed_gamma - 1.0) < 1e-9) return;
  auto convert = [&](float v) -> float {
    v = std::max(v, 0.0f);
    if (g.gamma_off) {
      v = std::min(v, 1.0f);
      return v < 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
    }
    return float(std::pow(double(v), g.assumed_gamma));
  };
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      glm::vec4 c = film.get(x, y);
      film.set(x, y, {convert(c.r), convert(c.g), convert(c.b), c.a});
    }
}

// A pixel with a NaN or infinite channel (a numerical failure the checks on
// input did not catch) would poison the image silently: it is made black and
// counted, and the count is reported (RenderStats::bad_pixels).
uint64_t sanitize_film(Film& film) {
  uint64_t bad = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      glm::vec4 c = film.get(x, y);
      if (std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a)) continue;
      ++bad;
      film.set(x, y, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    }
  return bad;
}

}  // namespace

Film render_scene(const SceneDesc& desc, const RenderSettings& settings, RenderStats* stats_out) {
  check_settings(settings);
  auto t_build = Clock::now();
  std::unique_ptr<Scene> built = Scene::build(desc);
  double build_seconds = seconds_since(t_build);
  Film film = render_built(*built, settings, stats_out);
  if (stats_out) stats_out->build_seconds = build_seconds;
  return film;
}

Film render_built(const Scene& built, const RenderSettings& settings_in, RenderStats* stats_out) {
  check_settings(settings_in);
  RenderSettings settings = settings_in;
  // POV-Ray compares AA colours as working values decoded by assumed_gamma
  // and encoded by the antialias gamma: one power law g / G.
  const GlobalSettings& globals = built.globals();
  if (!globals.gamma_off && globals.assumed_gamma > 0.0 && settings.aa.gamma > 0.0)
    settings.aa.gamma /= globals.assumed_gamma;
  const CameraDesc& camera_desc = settings.camera ? *settings.camera : built.camera();
  const Scene* scene = &built;
  const double build_seconds = 0.0;  // render_scene fills it in

  IntegratorChoice choice = choose_integrator(built, settings.integrator);
  int threads = settings.threads > 0 ? settings.threads : tbb::this_task_arena::max_concurrency();
  if (choice.kind == IntegratorKind::Path) {
    if (!scene->has_pbr() && scene->physical_lights().empty() && !scene->environment())
      throw Error("the path tracer needs a physically based scene (glTF materials, physical "
                  "lights or an environment); POV-Ray light_sources and finishes have no physical "
                  "units: render this scene with --integrator whitted (its radiosity{} block, if "
                  "any, gives diffuse interreflection)");
    RenderStats st;
    auto t_render = Clock::now();
    Film film = render_path(*scene, settings, threads, st, &camera_desc);
    st.seconds = seconds_since(t_render);
    st.build_seconds = build_seconds;
    st.width = settings.width;
    st.height = settings.height;
    st.threads = threads;
    st.integrator = "path";
    st.explanation = choice.features;
    st.explanation.insert(st.explanation.begin(), choice.summary);
    st.bad_pixels = sanitize_film(film);
    if (stats_out) *stats_out = st;
    return film;
  }

  const int w = settings.width, h = settings.height, bs = settings.aa.block_size;
  Film film(w, h);
  Camera camera(camera_desc, w, h);
  WhittedIntegrator integrator(*scene, settings.max_depth,
                               {settings.radiosity_samples, settings.radiosity_deeper_samples});

  // POV-Ray's irradiance cache, filled by the pretrace below (radiosity_pretrace.h).
  std::unique_ptr<RadiosityCache> rad_cache;
  if (globals.radiosity.enabled && !settings.radiosity_reference && settings.radiosity_samples == 0 &&
      settings.radiosity_deeper_samples == 0)
    rad_cache = std::make_unique<RadiosityCache>(globals.radiosity, camera_desc.location);
  RadiosityPretraceStats rad_pretrace, rad_final;
  double rad_pretrace_seconds = 0.0;

  const std::vector<BlockRect> blocks = make_blocks(w, h, bs);
  const int block_count = int(blocks.size());
  std::atomic<int> blocks_done{0};
  std::mutex merge_mutex;
  RayCounters totals;
  SamplerCounts sample_totals;
  std::mutex progress_mutex;
  auto last_progress = Clock::now();

  // Our own arena: the host's TBB settings are left alone (no global_control
  // in the library; a program that wants more workers than cores sets one).
  tbb::task_arena arena(threads);
  auto t_render = Clock::now();
  arena.execute([&] {
    if (rad_cache) {
      auto t_pretrace = Clock::now();
      rad_pretrace = radiosity_pretrace(
          *rad_cache, w, h, blocks, bs,
          [&](double fx, double fy, RadiosityTile& tile, RayCounters& rc) {
            Ray ray = camera.ray(fx, fy);
            integrator.trace_camera(ray, rc, camera.tmax(ray), &tile);
          },
          totals, settings.cancel);
      rad_pretrace_seconds = seconds_since(t_pretrace);
    }
    // One block of the final render; `tile` is its radiosity cache state.
    auto render_one = [&](int b, RadiosityTile* tile) {
      const BlockRect& rect = blocks[size_t(b)];
      RayCounters counters;
      SamplerCounts samples;
      TraceSampleFn trace = [&](double fx, double fy) {
        Ray ray = camera.ray(fx, fy);
        return integrator.trace_camera(ray, counters, camera.tmax(ray), tile);
      };
      render_block(settings.aa, rect, trace, film, samples);
      {
        std::lock_guard<std::mutex> lock(merge_mutex);
        totals += counters;
        sample_totals += samples;
      }
      int done = ++blocks_done;
      if (settings.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        if (done == block_count || seconds_since(last_progress) > 0.1) {
          last_progress = Clock::now();
          settings.progress(double(done) / block_count);
        }
      }
    };
    if (rad_cache) {
      // In waves of blocks that see the samples of the waves before (radiosity_pretrace.h).
      rad_final = radiosity_final(*rad_cache, blocks, bs,
                                  [&](int b, RadiosityTile& tile) { render_one(b, &tile); },
                                  settings.cancel);
      return;
    }
    tbb::parallel_for(tbb::blocked_range<int>(0, block_count, 1), [&](const tbb::blocked_range<int>& r) {
      for (int b = r.begin(); b < r.end(); ++b) {
        if (settings.cancel && settings.cancel->load(std::memory_order_relaxed)) return;
        render_one(b, nullptr);
      }
    });
  });

  if (settings.aovs) whitted_aovs(*scene, camera, w, h, threads, *settings.aovs);
  working_to_linear(globals, film);
  const uint64_t bad_pixels = sanitize_film(film);
  if (stats_out) {
    RenderStats& st = *stats_out;
    st = RenderStats{};
    st.seconds = seconds_since(t_render);
    st.build_seconds = build_seconds;
    st.camera_rays = totals.camera;
    st.reflected_rays = totals.reflected;
    st.refracted_rays = totals.refracted;
    st.shadow_rays = totals.shadow;
    st.radiosity_rays = totals.radiosity;
    st.radiosity_gathered = rad_pretrace.gathered + rad_final.gathered;
    st.radiosity_reused = rad_pretrace.reused + rad_final.reused;
    st.radiosity_passes = rad_pretrace.passes;
    st.radiosity_pretrace_rays = rad_pretrace.rays;
    st.radiosity_pretrace_seconds = rad_pretrace_seconds;
    st.adc_saved = totals.adc_saved;
    st.depth_limited = totals.depth_limited;
    st.supersampled_pixels = sample_totals.supersampled_pixels;
    st.aa_samples = sample_totals.aa_samples;
    st.width = w;
    st.height = h;
    st.threads = threads;
    st.integrator = "whitted";
    st.bad_pixels = bad_pixels;
    st.cancelled = settings.cancel && settings.cancel->load();
    st.explanation = choice.features;
    st.explanation.insert(st.explanation.begin(), choice.summary);
  }
  return film;
}

}  // namespace lucent
