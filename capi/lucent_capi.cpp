// The C ABI (capi/include/lucent.h) over the C++ core: versions, the device,
// the defaults of the ABI structs, and loading scene files. Every entry point
// runs inside capi::guarded, so no exception crosses the boundary (Embree's C
// API does the same). Scene verbs are in capi_scene.cpp, meshes in
// capi_mesh.cpp, textures and materials in capi_materials.cpp, the camera in
// capi_camera.cpp, snapshots in capi_snapshot.cpp, rendering in capi_render.cpp.
#include "capi/capi_internal.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <string>

#include "importers/scene_loader.h"

using lucent::capi::fail;
using lucent::capi::guarded;
using lucent::capi::in;
using lucent::capi::kBad;
using lucent::capi::report;

namespace lucent::capi {

void fill_defaults(LucentRenderSettings& s) {
  lucent::RenderSettings d;
  s = LucentRenderSettings{};
  s.struct_size = sizeof(LucentRenderSettings);
  s.width = d.width;
  s.height = d.height;
  s.samples = d.spp;
  s.integrator = LUCENT_INTEGRATOR_AUTO;
  s.max_bounces = d.path.max_bounces;
  s.max_diffuse = d.path.max_diffuse;
  s.max_glossy = d.path.max_glossy;
  s.max_transmission = d.path.max_transmission;
  s.max_transparent = d.path.max_transparent;
  s.clamp_indirect = d.path.clamp_indirect;
  s.radiosity_samples = 0;         // the integrator's own (0.3)
  s.radiosity_deeper_samples = 0;  // (0.3)
}

void fill_defaults(LucentPbrMaterial& m) {
  m = LucentPbrMaterial{};
  m.struct_size = sizeof(LucentPbrMaterial);
  for (float& c : m.base_color) c = 1.0f;
  m.metallic = 0.0f;
  m.roughness = 0.5f;
  m.emission_strength = 1.0f;
  m.ior = 1.5f;
  m.double_sided = 1;
  m.alpha_mode = LUCENT_ALPHA_OPAQUE;
  m.alpha_cutoff = 0.5f;
  m.specular = 1.0f;
  m.base_color_texture = m.metallic_texture = m.roughness_texture = -1;
  m.normal_texture = m.emission_texture = m.alpha_texture = -1;
  m.normal_strength = 1.0f;
}

void fill_defaults(LucentPovMaterial& m) {
  m = LucentPovMaterial{};
  m.struct_size = sizeof(LucentPovMaterial);
  for (float& c : m.color) c = 1.0f;
  const lucent::FinishDesc f;  // POV-Ray's defaults, as the SDL importer has them
  m.ambient = float(f.ambient.r);
  m.diffuse = float(f.diffuse);
  m.brilliance = float(f.brilliance);
  m.phong = float(f.phong);
  m.phong_size = float(f.phong_size);
  m.specular = float(f.specular);
  m.roughness = float(f.roughness);
  m.ior = float(lucent::InteriorDesc{}.ior);
}

}  // namespace lucent::capi

extern "C" {

uint32_t lucent_version(void) { return LUCENT_VERSION; }

const char* lucent_last_error(void) { return lucent::capi::last_error().c_str(); }

LucentStatus lucent_device_create(int32_t threads, LucentDevice** out) {
  if (!out) return fail(kBad, "out_device is null");
  *out = nullptr;
  if (!in(threads, 0, 1024)) return fail(kBad, "threads must be 0 (all cores) to 1024, not " + std::to_string(threads));
  return guarded(kBad, [&] {
    auto d = std::make_unique<LucentDevice>();
    d->state = std::make_shared<lucent::capi::DeviceState>();
    d->state->threads = threads;
    d->state->memory_limit = lucent::default_memory_limit();
    *out = d.release();
    return LUCENT_OK;
  });
}

LucentStatus lucent_device_set_error_callback(LucentDevice* device, LucentErrorFn fn, void* user) {
  if (!device) return fail(kBad, "device is null");
  device->state->error_fn = fn;
  device->state->error_user = user;
  return LUCENT_OK;
}

LucentStatus lucent_device_set_memory_limit(LucentDevice* device, uint64_t bytes) {
  if (!device) return fail(kBad, "device is null");
  device->state->memory_limit = bytes ? bytes : lucent::default_memory_limit();
  return LUCENT_OK;
}

void lucent_device_release(LucentDevice* device) { delete device; }

LucentStatus lucent_render_settings_defaults(LucentRenderSettings* s, uint32_t size) {
  return lucent::capi::defaults_into(s, size, "settings");
}

LucentStatus lucent_pbr_material_defaults(LucentPbrMaterial* m, uint32_t size) {
  return lucent::capi::defaults_into(m, size, "material");
}

LucentStatus lucent_pov_material_defaults(LucentPovMaterial* m, uint32_t size) {
  return lucent::capi::defaults_into(m, size, "material");
}

// The 0.2 entry points (callers built against 0.2 fill 0.2 structs).
LucentStatus lucent_render_settings_init(LucentRenderSettings* s) {
  return lucent_render_settings_defaults(s, LUCENT_RENDER_SETTINGS_SIZE_0_2);
}

LucentStatus lucent_pbr_material_init(LucentPbrMaterial* m) {
  return lucent_pbr_material_defaults(m, LUCENT_PBR_MATERIAL_SIZE_0_2);
}

LucentStatus lucent_pov_material_init(LucentPovMaterial* m) {
  return lucent_pov_material_defaults(m, LUCENT_POV_MATERIAL_SIZE_0_2);
}

LucentStatus lucent_live_counts(LucentLiveCounts* counts) {
  // As the defaults functions: a success leaves lucent_last_error alone.
  using lucent::capi::LiveKind;
  auto n = [](LiveKind k) { return lucent::capi::g_live[size_t(k)].load(std::memory_order_relaxed); };
  LucentLiveCounts c{};
  c.struct_size = sizeof c;
  c.devices = n(LiveKind::Device);
  c.scenes = n(LiveKind::Scene);
  c.renders = n(LiveKind::Render);
  c.exports = n(LiveKind::Export);
  c.snapshots = n(LiveKind::Snapshot);
  try {
    std::string bad = lucent::capi::copy_out(c, counts, "counts");
    return bad.empty() ? LUCENT_OK : fail(kBad, bad);
  } catch (...) {  // only the error message allocates
    return LUCENT_ERROR_OUT_OF_MEMORY;
  }
}

LucentStatus lucent_scene_load_file(LucentDevice* device, const char* path, int32_t image_width,
                                    int32_t image_height, LucentScene** out) {
  const lucent::capi::DeviceState* dev = device ? device->state.get() : nullptr;
  if (!out) return report(dev, fail(kBad, "out_scene is null"));
  *out = nullptr;
  if (!path) return report(dev, fail(kBad, "path is null"));
  if (!in(image_width, 1, 65536) || !in(image_height, 1, 65536))
    return report(dev, fail(kBad, "image_width and image_height must be 1 to 65536"));
  return report(dev, guarded(LUCENT_ERROR_SCENE, [&] {
    lucent::MemoryBudgetScope budget(std::make_shared<lucent::MemoryBudget>(
        dev ? dev->memory_limit.load() : lucent::default_memory_limit(), "lucent_device_set_memory_limit"));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      return fail(LUCENT_ERROR_IO, std::string("cannot open scene '") + path + "'");
    auto desc = std::make_shared<lucent::SceneDesc>();
    if (lucent::scene_format(path) == lucent::SceneFormat::Unknown)
      return fail(kBad, std::string("'") + path + "': not a .pov, .gltf or .glb scene");
    lucent::LoadOptions o;
    o.pov.image_width = o.gltf.image_width = image_width;
    o.pov.image_height = o.gltf.image_height = image_height;
    std::vector<std::string> warnings;
    o.gltf.warnings = &warnings;
    *desc = lucent::load_scene(path, o);
    auto scene = std::make_unique<LucentScene>();
    if (device) scene->device = device->state;
    lucent::capi::adopt(*scene, std::move(*desc));
    *out = scene.release();
    return LUCENT_OK;
  }));
}

}  // extern "C"
