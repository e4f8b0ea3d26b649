// The C ABI (capi/include/lucent.h) over the C++ core: versions, settings,
// loading scene files and rendering. Every entry point runs inside
// capi::guarded, so no exception crosses the boundary (Embree's C API does
// the same); scene building from arrays is capi_scene.cpp.
#include "capi/capi_internal.h"

#include <cmath>
#include <filesystem>
#include <string>

#include "importers/gltf/gltf_importer.h"
#include "importers/pov/pov_importer.h"

namespace {

using lucent::capi::fail;
using lucent::capi::guarded;
using lucent::capi::in;

LucentStatus check(const LucentRenderSettings& s) {
  if (s.struct_size < sizeof(LucentRenderSettings))
    return fail(LUCENT_ERROR_INVALID_ARGUMENT,
                "settings.struct_size is too small: call lucent_render_settings_init first");
  if (!in(s.width, 1, 65536) || !in(s.height, 1, 65536))
    return fail(LUCENT_ERROR_INVALID_ARGUMENT, "width and height must be 1 to 65536");
  if (!in(s.samples, 1, 1 << 24)) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "samples must be 1 to 16777216");
  if (!in(s.integrator, 0, 2)) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "integrator must be 0, 1 or 2");
  for (int32_t v : {s.max_bounces, s.max_diffuse, s.max_glossy, s.max_transmission, s.max_transparent})
    if (!in(v, 0, 1024)) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "depth limits must be 0 to 1024");
  if (!std::isfinite(s.clamp_indirect) || s.clamp_indirect < 0.0)
    return fail(LUCENT_ERROR_INVALID_ARGUMENT, "clamp_indirect must be finite and not negative");
  if (!in(s.threads, 0, 1024)) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "threads must be 0 to 1024");
  return LUCENT_OK;
}

}  // namespace

extern "C" {

uint32_t lucent_version(void) { return LUCENT_VERSION; }

const char* lucent_last_error(void) { return lucent::capi::last_error().c_str(); }

LucentStatus lucent_render_settings_init(LucentRenderSettings* s) {
  if (!s) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "settings is null");
  lucent::RenderSettings d;
  *s = LucentRenderSettings{};
  s->struct_size = sizeof(LucentRenderSettings);
  s->width = d.width;
  s->height = d.height;
  s->samples = d.spp;
  s->integrator = LUCENT_INTEGRATOR_AUTO;
  s->max_bounces = d.path.max_bounces;
  s->max_diffuse = d.path.max_diffuse;
  s->max_glossy = d.path.max_glossy;
  s->max_transmission = d.path.max_transmission;
  s->max_transparent = d.path.max_transparent;
  s->clamp_indirect = d.path.clamp_indirect;
  return LUCENT_OK;
}

LucentStatus lucent_scene_load_file(const char* path, int32_t image_width, int32_t image_height,
                                    LucentScene** out) {
  if (!out) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "out_scene is null");
  *out = nullptr;
  if (!path) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "path is null");
  if (!in(image_width, 1, 65536) || !in(image_height, 1, 65536))
    return fail(LUCENT_ERROR_INVALID_ARGUMENT, "image_width and image_height must be 1 to 65536");
  return guarded(LUCENT_ERROR_SCENE, [&] {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      return fail(LUCENT_ERROR_IO, std::string("cannot open scene '") + path + "'");
    auto desc = std::make_shared<lucent::SceneDesc>();
    if (lucent::is_gltf_path(path)) {
      lucent::GltfOptions o;
      o.image_width = image_width;
      o.image_height = image_height;
      std::vector<std::string> warnings;
      o.warnings = &warnings;
      *desc = lucent::load_gltf_scene(path, o);
    } else {
      std::string ext = std::filesystem::path(path).extension().string();
      for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
      if (ext != ".pov")
        return fail(LUCENT_ERROR_INVALID_ARGUMENT,
                    std::string("'") + path + "': not a .pov, .gltf or .glb scene");
      lucent::PovOptions o;
      o.image_width = image_width;
      o.image_height = image_height;
      *desc = lucent::load_pov_scene(path, o);
    }
    *out = new LucentScene{std::move(desc)};
    return LUCENT_OK;
  });
}

void lucent_scene_release(LucentScene* scene) { delete scene; }

LucentStatus lucent_render_create(const LucentScene* scene, const LucentRenderSettings* settings,
                                  LucentRender** out) {
  if (!out) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "out_render is null");
  *out = nullptr;
  if (!scene) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "scene is null");
  if (!settings) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "settings is null");
  if (LucentStatus st = check(*settings); st != LUCENT_OK) return st;
  return guarded(LUCENT_ERROR_INVALID_ARGUMENT, [&] {
    auto r = std::make_unique<LucentRender>();
    r->desc = scene->desc;
    lucent::RenderSettings& s = r->settings;
    s.width = settings->width;
    s.height = settings->height;
    s.spp = settings->samples;
    s.integrator = static_cast<lucent::IntegratorKind>(settings->integrator);
    s.path.max_bounces = settings->max_bounces;
    s.path.max_diffuse = settings->max_diffuse;
    s.path.max_glossy = settings->max_glossy;
    s.path.max_transmission = settings->max_transmission;
    s.path.max_transparent = settings->max_transparent;
    s.path.clamp_indirect = settings->clamp_indirect;
    s.threads = settings->threads;
    s.seed = settings->seed;
    s.progressive = settings->progressive != 0;
    s.cancel = &r->cancel;
    r->pixels.assign(size_t(s.width) * size_t(s.height) * 4, 0.0f);
    *out = r.release();
    return LUCENT_OK;
  });
}

LucentStatus lucent_render_run(LucentRender* r, LucentProgressFn progress, void* user) {
  if (!r) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "render is null");
  return guarded(LUCENT_ERROR_SCENE, [&] {
    lucent::RenderSettings s = r->settings;
    int samples_done = 0;
    if (progress) {
      s.progress = [&](double f) { progress(user, f, samples_done); };
      s.on_pass = [&](const lucent::Film&, int done) { samples_done = done; };
    }
    lucent::RenderStats stats;
    lucent::Film film = lucent::render_scene(*r->desc, s, &stats);
    const int w = film.width(), h = film.height();
    for (int y = 0; y < h; ++y)  // the film's row 0 is the top
      for (int x = 0; x < w; ++x) {
        const glm::vec4& p = film.get(x, h - 1 - y);
        float* o = &r->pixels[(size_t(y) * size_t(w) + size_t(x)) * 4];
        o[0] = p.r;
        o[1] = p.g;
        o[2] = p.b;
        o[3] = p.a;
      }
    r->integrator = stats.integrator;
    bool cancelled = stats.cancelled || r->cancel.load();
    r->cancel = false;  // the next run starts afresh
    return cancelled ? fail(LUCENT_ERROR_CANCELLED, "the render was cancelled") : LUCENT_OK;
  });
}

LucentStatus lucent_render_cancel(LucentRender* r) {
  if (!r) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "render is null");
  r->cancel = true;
  return LUCENT_OK;
}

LucentStatus lucent_render_read_pixels(const LucentRender* r, float* rgba, size_t count) {
  if (!r) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "render is null");
  if (!rgba) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "rgba is null");
  if (count != r->pixels.size())
    return fail(LUCENT_ERROR_INVALID_ARGUMENT, "float_count is " + std::to_string(count) +
                                                   ", but the image has " +
                                                   std::to_string(r->pixels.size()) + " floats");
  std::copy(r->pixels.begin(), r->pixels.end(), rgba);
  return LUCENT_OK;
}

const char* lucent_render_integrator(const LucentRender* r) { return r ? r->integrator.c_str() : ""; }

void lucent_render_release(LucentRender* r) { delete r; }

}  // extern "C"
