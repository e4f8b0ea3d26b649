// The C ABI's renders: settings checked and copied, a blocking run whose
// progress, samples and pixels other threads may poll and read at any time
// (atomics, and a mutex around the pixels of the last finished pass), the
// pass callback, cancel, and the AOV passes read back with row 0 at the
// bottom.
#include <chrono>
#include <cmath>
#include <thread>

#include "capi/capi_internal.h"

namespace {

using lucent::capi::fail;
using lucent::capi::guarded;
using lucent::capi::in;
using lucent::capi::kBad;
using lucent::capi::on_render;
using lucent::capi::report;

// Checks settings read as this library's LucentRenderSettings.
LucentStatus check(const LucentRenderSettings& s) {
  if (!in(s.width, 1, 65536) || !in(s.height, 1, 65536)) return fail(kBad, "width and height must be 1 to 65536");
  if (!in(s.samples, 1, 1 << 24)) return fail(kBad, "samples must be 1 to 16777216");
  if (!in(s.integrator, 0, 2)) return fail(kBad, "integrator must be 0, 1 or 2");
  for (int32_t v : {s.max_bounces, s.max_diffuse, s.max_glossy, s.max_transmission, s.max_transparent})
    if (!in(v, 0, 1024)) return fail(kBad, "depth limits must be 0 to 1024");
  if (!std::isfinite(s.clamp_indirect) || s.clamp_indirect < 0.0)
    return fail(kBad, "clamp_indirect must be finite and not negative");
  if (!in(s.threads, 0, 1024)) return fail(kBad, "threads must be 0 to 1024");
  if (s.passes >= (1u << 4)) return fail(kBad, "passes has unknown bits (known: 1 << 0 .. 1 << 3)");
  if (!in(s.radiosity_samples, 0, 65536) || !in(s.radiosity_deeper_samples, 0, 65536))
    return fail(kBad, "radiosity_samples and radiosity_deeper_samples must be 0 (the default) to 65536");
  return LUCENT_OK;
}

// Copies `channels` floats per pixel from top-row-first `src` to
// bottom-row-first `dst`.
void flip_rows(const float* src, float* dst, int w, int h, int channels) {
  const size_t row = size_t(w) * size_t(channels);
  for (int y = 0; y < h; ++y) std::copy(src + size_t(h - 1 - y) * row, src + size_t(h - y) * row, dst + size_t(y) * row);
}

void film_to_rgba(const lucent::Film& film, std::vector<float>& out) {
  const int w = film.width(), h = film.height();
  out.resize(size_t(w) * size_t(h) * 4);
  for (int y = 0; y < h; ++y)  // the film's row 0 is the top
    for (int x = 0; x < w; ++x) {
      const glm::vec4& p = film.get(x, h - 1 - y);
      float* o = &out[(size_t(y) * size_t(w) + size_t(x)) * 4];
      o[0] = p.r;
      o[1] = p.g;
      o[2] = p.b;
      o[3] = p.a;
    }
}

}  // namespace

extern "C" {

LucentStatus lucent_render_create(const LucentScene* scene, const LucentRenderSettings* settings,
                                  LucentRender** out) {
  if (!out) return report(scene ? scene->device.get() : nullptr, fail(kBad, "out_render is null"));
  *out = nullptr;
  return lucent::capi::on_scene(scene, [&] {
    LucentRenderSettings given;  // the caller's struct, as this library's
    if (std::string bad = lucent::capi::copy_in(settings, given, "settings"); !bad.empty()) return fail(kBad, bad);
    if (LucentStatus st = check(given); st != LUCENT_OK) return st;
    auto r = std::make_unique<LucentRender>();
    r->device = scene->device;
    r->snapshot = scene->snapshot();
    r->camera = scene->base.camera;
    lucent::RenderSettings& s = r->settings;
    s.width = given.width;
    s.height = given.height;
    s.spp = given.samples;
    s.integrator = static_cast<lucent::IntegratorKind>(given.integrator);
    s.path.max_bounces = given.max_bounces;
    s.path.max_diffuse = given.max_diffuse;
    s.path.max_glossy = given.max_glossy;
    s.path.max_transmission = given.max_transmission;
    s.path.max_transparent = given.max_transparent;
    s.path.clamp_indirect = given.clamp_indirect;
    s.threads = given.threads > 0 ? given.threads : scene->device ? scene->device->threads : 0;
    s.seed = given.seed;
    s.progressive = given.progressive != 0;
    s.radiosity_samples = given.radiosity_samples;
    s.radiosity_deeper_samples = given.radiosity_deeper_samples;
    r->passes = given.passes | 1u;
    r->pixels.assign(size_t(s.width) * size_t(s.height) * 4, 0.0f);
    *out = r.release();
    return LUCENT_OK;
  });
}

LucentStatus lucent_render_set_pass_callback(LucentRender* r, LucentPassFn fn, void* user) {
  return on_render(r, [&] {
    if (r->running) return fail(kBad, "the pass callback cannot change while the render runs");
    r->pass_fn = fn;
    r->pass_user = user;
    return LUCENT_OK;
  });
}

LucentStatus lucent_render_run(LucentRender* r, LucentProgressFn progress, void* user) {
  if (!r) return fail(kBad, "render is null");
  if (r->running.exchange(true)) return report(r->device.get(), fail(kBad, "the render is already running"));
  r->run_thread = std::this_thread::get_id();
  std::shared_ptr<lucent::capi::DeviceState> device = r->device;
  LucentStatus status = guarded(LUCENT_ERROR_SCENE, [&] {
    r->done = 0.0;
    r->samples = 0;
    lucent::RenderSettings s = r->settings;
    s.cancel = &r->cancel;
    lucent::AovBuffers aovs;
    aovs.want_depth = (r->passes >> LUCENT_PASS_DEPTH) & 1u;
    aovs.want_normal = (r->passes >> LUCENT_PASS_NORMAL) & 1u;
    aovs.want_albedo = (r->passes >> LUCENT_PASS_ALBEDO) & 1u;
    if (aovs.want_depth || aovs.want_normal || aovs.want_albedo) s.aovs = &aovs;
    s.progress = [&](double f) {
      r->done = f;
      if (progress) progress(user, f, r->samples.load());
    };
    std::vector<float> staging;  // the worker's copy, handed to the pass callback
    int pass_calls = 0;
    s.on_pass = [&](const lucent::Film& film, int done) {
      film_to_rgba(film, staging);
      {
        std::lock_guard<std::mutex> lock(r->pixels_mutex);
        r->pixels = staging;
      }
      r->samples = done;
      ++pass_calls;
      if (r->pass_fn) r->pass_fn(r->pass_user, done, staging.data(), film.width(), film.height());
    };
    lucent::RenderStats stats;
    auto t_build = std::chrono::steady_clock::now();
    bool built_now = false;
    std::shared_ptr<const lucent::Scene> built = r->snapshot->scene_for(r->camera, r->cancel, &built_now);
    if (!built) return fail(LUCENT_ERROR_CANCELLED, "the render was cancelled (while its scene was being built)");
    r->build_seconds =
        built_now ? std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count() : 0.0;
    s.camera = r->camera;
    lucent::Film film = lucent::render_built(*built, s, &stats);
    film_to_rgba(film, staging);
    {
      std::lock_guard<std::mutex> lock(r->pixels_mutex);
      r->pixels = staging;
      r->aovs = std::move(aovs);
    }
    if (stats.integrator == "path") r->samples = stats.path_spp;
    r->integrator = stats.integrator == "whitted" ? "whitted" : "path";
    bool cancelled = stats.cancelled || r->cancel.load();
    if (!cancelled) r->done = 1.0;
    if (pass_calls == 0 && r->pass_fn) r->pass_fn(r->pass_user, r->samples, staging.data(), film.width(), film.height());
    return cancelled ? fail(LUCENT_ERROR_CANCELLED, "the render was cancelled") : LUCENT_OK;
  });
  r->cancel = false;  // the next run starts afresh
  if (r->release_in_run) {
    delete r;  // released from one of this run's callbacks
  } else {
    r->run_thread = std::thread::id();
    r->running = false;  // the last touch of *r: a waiting release may delete it now
  }
  return report(device.get(), status);
}

LucentStatus lucent_render_cancel(LucentRender* r) {
  if (!r) return fail(kBad, "render is null");
  r->cancel = true;
  return LUCENT_OK;
}

LucentStatus lucent_render_poll(const LucentRender* r, double* out_done, int32_t* out_samples, int32_t* out_running) {
  if (!r) return fail(kBad, "render is null");
  if (out_done) *out_done = r->done.load();
  if (out_samples) *out_samples = r->samples.load();
  if (out_running) *out_running = r->running.load() ? 1 : 0;
  return LUCENT_OK;
}

LucentStatus lucent_render_read_pixels(const LucentRender* r, float* rgba, size_t count) {
  return on_render(r, [&] {
    if (!rgba) return fail(kBad, "rgba is null");
    std::lock_guard<std::mutex> lock(r->pixels_mutex);
    if (count != r->pixels.size())
      return fail(kBad, "float_count is " + std::to_string(count) + ", but the image has " +
                            std::to_string(r->pixels.size()) + " floats");
    std::copy(r->pixels.begin(), r->pixels.end(), rgba);
    return LUCENT_OK;
  });
}

int32_t lucent_pass_channels(int32_t pass) {
  switch (pass) {
    case LUCENT_PASS_COMBINED: return 4;
    case LUCENT_PASS_DEPTH: return 1;
    case LUCENT_PASS_NORMAL: return 3;
    case LUCENT_PASS_ALBEDO: return 3;
    default: return 0;
  }
}

LucentStatus lucent_render_read_pass(const LucentRender* r, int32_t pass, float* out, size_t count) {
  if (pass == LUCENT_PASS_COMBINED) return lucent_render_read_pixels(r, out, count);
  return on_render(r, [&] {
    if (!out) return fail(kBad, "out is null");
    const int channels = lucent_pass_channels(pass);
    if (channels == 0) return fail(kBad, "pass " + std::to_string(pass) + " is not a LucentPass");
    if (!((r->passes >> pass) & 1u)) return fail(kBad, "pass " + std::to_string(pass) + " was not asked for in settings.passes");
    if (r->running) return fail(kBad, "passes other than COMBINED can be read only after the run");
    const int w = r->settings.width, h = r->settings.height;
    const size_t n = size_t(w) * size_t(h) * size_t(channels);
    if (count != n)
      return fail(kBad, "float_count is " + std::to_string(count) + ", but the pass has " + std::to_string(n) + " floats");
    std::lock_guard<std::mutex> lock(r->pixels_mutex);
    const std::vector<float>& src = pass == LUCENT_PASS_DEPTH ? r->aovs.depth
                                    : pass == LUCENT_PASS_NORMAL ? r->aovs.normal
                                                                 : r->aovs.albedo;
    if (src.size() != n) return fail(kBad, "the pass is not there: the render has not run yet");
    flip_rows(src.data(), out, w, h, channels);
    return LUCENT_OK;
  });
}

const char* lucent_render_integrator(const LucentRender* r) { return r ? r->integrator.load() : ""; }

void lucent_render_release(LucentRender* r) {
  if (!r) return;
  // Misuse (releasing a running render): stop it and wait for its run to
  // end; from a callback of the run itself, the run frees it when it ends.
  if (r->running && r->run_thread.load() == std::this_thread::get_id()) {
    r->cancel = true;
    r->release_in_run = true;
    return;
  }
  if (r->running) {
    r->cancel = true;
    while (r->running) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  delete r;
}

}  // extern "C"
