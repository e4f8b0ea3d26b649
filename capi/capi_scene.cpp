// The C ABI's scene-building verbs: a scene made from the caller's arrays
// (camera, materials, meshes, instances, lights, world). Everything is
// validated before it is copied: null pointers, counts, indices out of range,
// NaN and infinities give LUCENT_ERROR_INVALID_ARGUMENT.
#include <cmath>

#include "capi/capi_internal.h"

namespace lucent::capi {
CameraDesc camera_desc(const LucentCamera& c);
LucentStatus check_camera(const LucentCamera* c);
MeshDesc mesh_desc(const LucentMeshData* m, int material_count);
}  // namespace lucent::capi

namespace {

using lucent::capi::fail;
using lucent::capi::guarded;
using lucent::capi::kBad;
using lucent::capi::on_scene;
using lucent::Vec3;

bool finite(const float* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

Vec3 vec3(const float* v) { return Vec3(v[0], v[1], v[2]); }

LucentStatus not_yet(const char* what) {
  return fail(LUCENT_ERROR_INTERNAL, std::string(what) + " is not implemented yet");
}

}  // namespace

extern "C" {

LucentStatus lucent_scene_create(LucentDevice* device, LucentScene** out) {
  if (!out) return lucent::capi::report(device ? device->state.get() : nullptr, fail(kBad, "out_scene is null"));
  *out = nullptr;
  return guarded(kBad, [&] {
    auto s = std::make_unique<LucentScene>();
    if (device) s->device = device->state;
    lucent::SceneDesc& d = s->desc_for_edit();
    d.source = "C ABI";
    d.camera.direction = Vec3(0, 0, -1);  // glTF's convention until set
    *out = s.release();
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_set_camera(LucentScene* scene, const LucentCamera* camera) {
  return on_scene(scene, [&] {
    if (LucentStatus st = lucent::capi::check_camera(camera); st != LUCENT_OK) return st;
    scene->desc_for_edit().camera = lucent::capi::camera_desc(*camera);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_material(LucentScene* scene, const LucentPbrMaterial* m, int32_t* out_index) {
  return on_scene(scene, [&] {
    if (!m) return fail(kBad, "material is null");
    if (!finite(m->base_color, 4) || !finite(m->emission, 3) || !std::isfinite(m->metallic) ||
        !std::isfinite(m->roughness) || !std::isfinite(m->emission_strength) || !std::isfinite(m->transmission) ||
        !std::isfinite(m->ior))
      return fail(kBad, "material values must be finite");
    if (m->emission_strength < 0.0f || m->emission[0] < 0.0f || m->emission[1] < 0.0f || m->emission[2] < 0.0f)
      return fail(kBad, "emission must not be negative");
    auto p = std::make_shared<lucent::PbrMaterialDesc>();
    p->base_color = lucent::Vec4(m->base_color[0], m->base_color[1], m->base_color[2], m->base_color[3]);
    p->metallic = std::clamp(double(m->metallic), 0.0, 1.0);
    p->roughness = std::clamp(double(m->roughness), 0.0, 1.0);
    p->emissive = vec3(m->emission);
    p->emissive_strength = m->emission_strength;
    p->transmission = std::clamp(double(m->transmission), 0.0, 1.0);
    p->ior = m->ior >= 1.0f ? m->ior : 1.5;
    p->double_sided = m->double_sided != 0;
    lucent::MaterialDesc md;
    md.pbr = p;
    int index = scene->desc_for_edit().add_material(md);
    if (out_index) *out_index = index;
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_pov_material(LucentScene* scene, const LucentPovMaterial*, int32_t*) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_add_pov_material"); });
}

LucentStatus lucent_scene_update_material(LucentScene* scene, int32_t, const LucentPbrMaterial*) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_update_material"); });
}

LucentStatus lucent_scene_add_texture_file(LucentScene* scene, const char*, int32_t, int32_t*) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_add_texture_file"); });
}

LucentStatus lucent_scene_add_texture_pixels(LucentScene* scene, const float*, int32_t, int32_t, int32_t, int32_t,
                                             int32_t*) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_add_texture_pixels"); });
}

LucentStatus lucent_scene_add_mesh(LucentScene* scene, const LucentMeshData* data, int32_t* out_mesh) {
  return on_scene(scene, [&] {
    lucent::MeshDesc m = lucent::capi::mesh_desc(data, int(scene->desc->materials.size()));
    lucent::SceneDesc& d = scene->desc_for_edit();
    d.meshes.push_back(std::move(m));
    if (out_mesh) *out_mesh = int32_t(d.meshes.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_update_mesh(LucentScene* scene, int32_t, const LucentMeshData*) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_update_mesh"); });
}

LucentStatus lucent_scene_remove_mesh(LucentScene* scene, int32_t) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_remove_mesh"); });
}

LucentStatus lucent_scene_add_instance(LucentScene* scene, int32_t mesh, const float matrix[16],
                                       int32_t* out_instance) {
  return on_scene(scene, [&] {
    if (!matrix) return fail(kBad, "matrix is null");
    if (!finite(matrix, 16)) return fail(kBad, "the matrix must be finite");
    const lucent::SceneDesc& cd = *scene->desc;
    if (mesh < 0 || size_t(mesh) >= cd.meshes.size())
      return fail(kBad, "mesh " + std::to_string(mesh) + " does not exist (the scene has " +
                            std::to_string(cd.meshes.size()) + ")");
    if (cd.materials.empty()) return fail(kBad, "add a material before placing meshes (instances use material 0)");
    lucent::Mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = matrix[4 * c + r];
    lucent::ObjectDesc o;
    o.shape = lucent::MeshRefDesc{mesh};
    o.transform = lucent::Transform::from_matrix(m);  // a singular matrix is an Error
    o.material = 0;
    lucent::SceneDesc& d = scene->desc_for_edit();
    d.objects.push_back(std::move(o));
    if (out_instance) *out_instance = int32_t(d.objects.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_set_instance_matrix(LucentScene* scene, int32_t, const float*) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_set_instance_matrix"); });
}

LucentStatus lucent_scene_remove_instance(LucentScene* scene, int32_t) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_remove_instance"); });
}

LucentStatus lucent_scene_add_light(LucentScene* scene, const LucentLight* l, int32_t* out_light) {
  return on_scene(scene, [&] {
    if (!l) return fail(kBad, "light is null");
    if (!lucent::capi::in(l->kind, 0, 4)) return fail(kBad, "light kind must be 0 to 4");
    if (!finite(l->position, 3) || !finite(l->direction, 3) || !finite(l->intensity, 3) ||
        !std::isfinite(l->radius) || !std::isfinite(l->angle) || !std::isfinite(l->inner_cone) ||
        !std::isfinite(l->outer_cone) || !finite(l->axis_u, 3) || !finite(l->size, 2))
      return fail(kBad, "light values must be finite");
    lucent::PhysicalLightDesc p;
    p.kind = static_cast<lucent::PhysicalLightDesc::Kind>(l->kind);
    p.position = vec3(l->position);
    p.direction = vec3(l->direction);
    p.intensity = vec3(l->intensity);
    p.radius = l->radius;
    p.angle = l->angle;
    p.inner_cone = l->inner_cone;
    p.outer_cone = l->outer_cone;
    p.axis_u = vec3(l->axis_u);
    p.size = lucent::Vec2(l->size[0], l->size[1]);
    lucent::PhysicalLight check(p);  // throws on negative or degenerate values
    lucent::SceneDesc& d = scene->desc_for_edit();
    d.physical_lights.push_back(p);
    if (out_light) *out_light = int32_t(d.physical_lights.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_update_light(LucentScene* scene, int32_t, const LucentLight*) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_update_light"); });
}

LucentStatus lucent_scene_remove_light(LucentScene* scene, int32_t) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_remove_light"); });
}

LucentStatus lucent_scene_set_world(LucentScene* scene, const float color[3], float strength) {
  return on_scene(scene, [&] {
    if (!color) return fail(kBad, "color is null");
    if (!finite(color, 3) || !std::isfinite(strength) || strength < 0.0f || color[0] < 0.0f || color[1] < 0.0f ||
        color[2] < 0.0f)
      return fail(kBad, "world colour and strength must be finite and not negative");
    lucent::EnvironmentDesc e;
    e.color = vec3(color);
    e.strength = strength;
    scene->desc_for_edit().environment.assign(1, e);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_set_world_texture(LucentScene* scene, int32_t, float, const float*) {
  return on_scene(scene, [&] { return not_yet("lucent_scene_set_world_texture"); });
}

void lucent_scene_release(LucentScene* scene) { delete scene; }

}  // extern "C"
