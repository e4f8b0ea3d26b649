// The C ABI's export for host importers (lucent_scene_export and the
// lucent_export_* calls of lucent.h): a loaded scene tessellated by
// core/scene/scene_export into world-space meshes with physically based
// materials, its camera and its lights, held by a LucentExport handle whose
// arrays live until it is released. Every entry point runs inside
// capi::guarded, so no exception crosses the boundary.
#include <cmath>
#include <string>

#include "capi/capi_internal.h"
#include "core/export/scene_export.h"

struct LucentExport {
  std::shared_ptr<lucent::capi::DeviceState> device;  // the scene's (for the error callback)
  lucent::SceneExport data;
  std::vector<float> positions_f, normals_f;  // every object's arrays, packed
  std::vector<size_t> offsets;                // per object: first float in positions_f
  lucent::capi::Live<lucent::capi::LiveKind::Export> live;
};

namespace {

using lucent::capi::fail;
using lucent::capi::guarded;
using lucent::capi::report;

void copy3(float out[3], const lucent::Vec3& v) {
  for (int i = 0; i < 3; ++i) out[i] = float(v[i]);
}

LucentPbrMaterial to_abi(const lucent::PbrMaterialDesc& p) {
  LucentPbrMaterial m{};
  m.struct_size = sizeof(LucentPbrMaterial);
  for (int i = 0; i < 4; ++i) m.base_color[i] = float(p.base_color[i]);
  m.metallic = float(p.metallic);
  m.roughness = float(p.roughness);
  copy3(m.emission, p.emissive);
  m.emission_strength = float(p.emissive_strength);
  m.transmission = float(p.transmission);
  m.ior = float(p.ior);
  m.double_sided = p.double_sided ? 1 : 0;
  m.alpha_mode = p.alpha_mode == lucent::PbrMaterialDesc::AlphaMode::Mask    ? LUCENT_ALPHA_MASK
                 : p.alpha_mode == lucent::PbrMaterialDesc::AlphaMode::Blend ? LUCENT_ALPHA_BLEND
                                                                             : LUCENT_ALPHA_OPAQUE;
  m.alpha_cutoff = float(p.alpha_cutoff);
  m.specular = float(p.specular);
  m.base_color_texture = m.metallic_texture = m.roughness_texture = -1;
  m.normal_texture = m.emission_texture = m.alpha_texture = -1;
  m.normal_strength = 1.0f;
  return m;
}

LucentStatus bad_export(const LucentExport* exp) {
  return exp ? LUCENT_OK : fail(LUCENT_ERROR_INVALID_ARGUMENT, "export is null");
}

// A failed argument check on an export, passed to its device's error callback.
LucentStatus bad_index(const LucentExport* exp, int32_t index, size_t count, const char* what) {
  if (index >= 0 && size_t(index) < count) return LUCENT_OK;
  return report(exp->device.get(),
                fail(LUCENT_ERROR_INVALID_ARGUMENT, std::string(what) + " index " + std::to_string(index) +
                                                        " out of range (the export has " + std::to_string(count) +
                                                        ")"));
}

}  // namespace

extern "C" {

LucentStatus lucent_scene_export(const LucentScene* scene, int32_t detail, LucentExport** out) {
  if (!out) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "out_export is null");
  *out = nullptr;
  if (!scene) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "scene is null");
  const lucent::capi::DeviceState* device = scene->device.get();
  if (detail < 1 || detail > 64)
    return report(device, fail(LUCENT_ERROR_INVALID_ARGUMENT, "detail must be 1 to 64"));
  return report(device, guarded(LUCENT_ERROR_SCENE, [&] {
    auto exp = std::make_unique<LucentExport>();
    exp->device = scene->device;
    std::shared_ptr<const lucent::SceneDesc> desc;
    {
      std::lock_guard<std::mutex> lock(scene->mutex);  // the scene's tables -> its SceneDesc snapshot
      desc = scene->desc();
    }
    exp->data = lucent::export_scene(*desc, detail);
    size_t floats = 0;
    for (const lucent::ExportedObject& o : exp->data.objects) {
      exp->offsets.push_back(floats);
      floats += 3 * o.mesh.positions.size();
    }
    exp->positions_f.reserve(floats);
    exp->normals_f.reserve(floats);
    for (const lucent::ExportedObject& o : exp->data.objects) {
      for (const lucent::Vec3& p : o.mesh.positions)
        exp->positions_f.insert(exp->positions_f.end(), {float(p.x), float(p.y), float(p.z)});
      for (const lucent::Vec3& n : o.mesh.normals)
        exp->normals_f.insert(exp->normals_f.end(), {float(n.x), float(n.y), float(n.z)});
    }
    *out = exp.release();
    return LUCENT_OK;
  }));
}

LucentStatus lucent_export_object_count(const LucentExport* exp, int32_t* out_count) {
  if (LucentStatus st = bad_export(exp)) return st;
  if (!out_count) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "out_count is null");
  *out_count = int32_t(exp->data.objects.size());
  return LUCENT_OK;
}

LucentStatus lucent_export_object(const LucentExport* exp, int32_t index, LucentExportObject* out) {
  if (LucentStatus st = bad_export(exp)) return st;
  if (!out) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "out_object is null");
  if (LucentStatus st = bad_index(exp, index, exp->data.objects.size(), "object")) return st;
  const lucent::ExportedObject& o = exp->data.objects[size_t(index)];
  size_t first = exp->offsets[size_t(index)];
  *out = LucentExportObject{};
  out->name = o.name.c_str();
  out->positions = exp->positions_f.data() + first;
  out->normals = exp->normals_f.data() + first;
  out->vertex_count = o.mesh.positions.size();
  out->indices = o.mesh.indices.data();
  out->triangle_count = o.mesh.triangle_count();
  out->material = to_abi(o.material);
  out->exact = o.exact ? 1 : 0;
  return LUCENT_OK;
}

LucentStatus lucent_export_warning_count(const LucentExport* exp, int32_t* out_count) {
  if (LucentStatus st = bad_export(exp)) return st;
  if (!out_count) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "out_count is null");
  *out_count = int32_t(exp->data.warnings.size());
  return LUCENT_OK;
}

const char* lucent_export_warning(const LucentExport* exp, int32_t index) {
  if (bad_export(exp) != LUCENT_OK) return "";
  if (bad_index(exp, index, exp->data.warnings.size(), "warning") != LUCENT_OK) return "";
  return exp->data.warnings[size_t(index)].c_str();
}

LucentStatus lucent_export_camera(const LucentExport* exp, LucentCamera* out) {
  if (LucentStatus st = bad_export(exp)) return st;
  if (!out) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "out_camera is null");
  const lucent::CameraDesc& c = exp->data.camera;
  double right = glm::length(c.right), up = glm::length(c.up), dir = glm::length(c.direction);
  // Filled here, then the 0.2 struct is written (the caller's may be no bigger).
  LucentCamera cam{};
  LucentCamera* const caller = out;
  out = &cam;
  bool ortho = c.kind == lucent::CameraDesc::Kind::Orthographic;
  out->kind = ortho ? LUCENT_CAMERA_ORTHOGRAPHIC : LUCENT_CAMERA_PERSPECTIVE;
  copy3(out->position, c.location);
  copy3(out->forward, c.direction);
  copy3(out->up, c.up);
  out->aspect = up > 0.0 ? float(right / up) : 1.0f;
  // The film spans up (vertically) at distance |direction|: tan(yfov / 2) = |up| / (2 |direction|).
  out->yfov = dir > 0.0 ? float(2.0 * std::atan(0.5 * up / dir)) : 1.0f;
  out->focal_length = 50.0f;
  out->sensor_width = 36.0f;
  out->sensor_height = 24.0f;
  out->sensor_fit = LUCENT_SENSOR_FIT_AUTO;
  out->ortho_scale = float(std::max(right, up));  // the larger film side (AUTO fit)
  out->shift_x = float(c.shift.x);
  out->shift_y = float(c.shift.y);
  out->clip_start = float(c.clip_start);
  out->clip_end = std::isfinite(c.clip_end) ? float(c.clip_end) : 1e30f;
  out->aperture_radius = float(c.aperture_radius);
  out->focus_distance = float(c.focus_distance);
  lucent::capi::write_struct(cam, caller, LUCENT_CAMERA_SIZE_0_2);
  return LUCENT_OK;
}

LucentStatus lucent_export_light_count(const LucentExport* exp, int32_t* out_count) {
  if (LucentStatus st = bad_export(exp)) return st;
  if (!out_count) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "out_count is null");
  *out_count = int32_t(exp->data.lights.size());
  return LUCENT_OK;
}

LucentStatus lucent_export_light(const LucentExport* exp, int32_t index, LucentLight* out) {
  if (LucentStatus st = bad_export(exp)) return st;
  if (!out) return fail(LUCENT_ERROR_INVALID_ARGUMENT, "out_light is null");
  if (LucentStatus st = bad_index(exp, index, exp->data.lights.size(), "light")) return st;
  const lucent::PhysicalLightDesc& l = exp->data.lights[size_t(index)];
  using Kind = lucent::PhysicalLightDesc::Kind;
  *out = LucentLight{};
  out->kind = l.kind == Kind::Spot          ? LUCENT_LIGHT_SPOT
              : l.kind == Kind::Directional ? LUCENT_LIGHT_DIRECTIONAL
              : l.kind == Kind::Rectangle   ? LUCENT_LIGHT_RECTANGLE
              : l.kind == Kind::Disk        ? LUCENT_LIGHT_DISK
                                            : LUCENT_LIGHT_POINT;
  copy3(out->position, l.position);
  copy3(out->direction, l.direction);
  copy3(out->intensity, l.intensity);
  out->radius = float(l.radius);
  out->spot_falloff = l.spot_falloff == lucent::PhysicalLightDesc::SpotFalloff::Cycles ? 1 : 0;
  out->camera_invisible = l.visible_to_camera ? 0 : 1;
  out->angle = float(l.angle);
  out->inner_cone = float(l.inner_cone);
  out->outer_cone = float(l.outer_cone);
  copy3(out->axis_u, l.axis_u);
  out->size[0] = float(l.size.x);
  out->size[1] = float(l.size.y);
  return LUCENT_OK;
}

void lucent_export_release(LucentExport* exp) { delete exp; }

}  // extern "C"
