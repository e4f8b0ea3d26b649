// The C ABI's scene verbs over the scene's tables (capi_internal.h): the
// camera, meshes, instances, lights and the world, with stable ids, updates
// and removal. Every argument is validated before anything changes: null
// pointers, ids out of range or removed, NaN and infinities give
// LUCENT_ERROR_INVALID_ARGUMENT and leave the scene as it was. Materials and
// textures are capi_materials.cpp.
#include <cmath>

#include "capi/capi_internal.h"

namespace {

using lucent::capi::fail;
using lucent::capi::finite;
using lucent::capi::guarded;
using lucent::capi::kBad;
using lucent::capi::on_scene;
using lucent::capi::vec3;
using lucent::Vec3;

std::string no_such(const char* what, int32_t id, size_t count) {
  return std::string(what) + " " + std::to_string(id) + " does not exist (ids 0 to " +
         std::to_string(int64_t(count) - 1) + ", removed ones excluded)";
}

bool live_mesh(const LucentScene& s, int32_t id) {
  return id >= 0 && size_t(id) < s.meshes.size() && s.meshes[size_t(id)] != nullptr;
}

lucent::Transform transform(const float* matrix) {
  if (!matrix) throw lucent::capi::BadArgument("matrix is null");
  for (int i = 0; i < 16; ++i)
    if (!std::isfinite(matrix[i])) throw lucent::capi::BadArgument("matrix[" + std::to_string(i) + "] is not finite");
  lucent::Mat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = matrix[4 * c + r];
  return lucent::Transform::from_matrix(m);  // a singular matrix is an Error (bad argument)
}

// LucentLight -> PhysicalLightDesc, checked (directions normalised, axis_u
// made perpendicular to the direction).
lucent::PhysicalLightDesc light_desc(const LucentLight* l) {
  using lucent::capi::BadArgument;
  if (!l) throw BadArgument("light is null");
  if (!lucent::capi::in(l->kind, 0, 4)) throw BadArgument("light.kind must be 0 to 4, not " + std::to_string(l->kind));
  std::string bad = lucent::capi::not_finite(
      "light", {{"position", l->position, 3}, {"direction", l->direction, 3}, {"intensity", l->intensity, 3},
                {"radius", &l->radius}, {"angle", &l->angle}, {"inner_cone", &l->inner_cone},
                {"outer_cone", &l->outer_cone}, {"axis_u", l->axis_u, 3}, {"size", l->size, 2}});
  if (!bad.empty()) throw BadArgument(bad);
  if (l->intensity[0] < 0.0f || l->intensity[1] < 0.0f || l->intensity[2] < 0.0f)
    throw BadArgument("light.intensity must not be negative");
  lucent::PhysicalLightDesc p;
  p.kind = static_cast<lucent::PhysicalLightDesc::Kind>(l->kind);
  p.position = vec3(l->position);
  p.direction = vec3(l->direction);
  p.intensity = vec3(l->intensity);
  p.radius = l->radius;
  p.angle = l->angle;
  p.inner_cone = l->inner_cone;
  p.outer_cone = l->outer_cone;
  p.size = lucent::Vec2(l->size[0], l->size[1]);
  if (!lucent::capi::in(l->spot_falloff, 0, 1)) throw BadArgument("light.spot_falloff must be 0 or 1");
  p.spot_falloff = l->spot_falloff ? lucent::PhysicalLightDesc::SpotFalloff::Cycles
                                   : lucent::PhysicalLightDesc::SpotFalloff::Gltf;
  p.visible_to_camera = l->camera_invisible == 0;
  if (l->kind != LUCENT_LIGHT_POINT) {
    double len = glm::length(p.direction);
    if (!(len > 1e-20)) throw BadArgument("light.direction must not be zero");
    p.direction /= len;
  }
  if (l->kind == LUCENT_LIGHT_RECTANGLE || l->kind == LUCENT_LIGHT_DISK) {
    if (!(l->size[0] > 0.0f) || !(l->size[1] > 0.0f)) throw BadArgument("light.size must be > 0 for area lights");
    Vec3 u = vec3(l->axis_u);
    u -= p.direction * glm::dot(u, p.direction);
    double len = glm::length(u);
    if (!(len > 1e-6 * std::max(1.0, double(glm::length(vec3(l->axis_u))))))
      throw BadArgument("light.axis_u must be non-zero and not parallel to light.direction");
    p.axis_u = u / len;
  }
  lucent::PhysicalLight check(p);  // the core's own checks (negative or degenerate values)
  return p;
}

}  // namespace

extern "C" {

LucentStatus lucent_scene_create(LucentDevice* device, LucentScene** out) {
  if (!out) return lucent::capi::report(device ? device->state.get() : nullptr, fail(kBad, "out_scene is null"));
  *out = nullptr;
  return guarded(kBad, [&] {
    auto s = std::make_unique<LucentScene>();
    if (device) s->device = device->state;
    s->base.source = "C ABI";
    LucentCamera c;
    lucent::capi::fill_defaults(c);
    s->base.camera = lucent::capi::camera_desc(c);
    *out = s.release();
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_set_camera(LucentScene* scene, const LucentCamera* camera) {
  return on_scene(scene, [&] {
    LucentCamera c;
    if (LucentStatus st = lucent::capi::check_camera(camera, &c); st != LUCENT_OK) return st;
    scene->base.camera = lucent::capi::camera_desc(c);  // no edited(): the geometry stays
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_mesh(LucentScene* scene, const LucentMeshData* data, int32_t* out_mesh) {
  return on_scene(scene, [&] {
    if (scene->meshes.size() >= size_t(INT32_MAX)) return fail(kBad, "too many meshes");
    lucent::MemoryBudgetScope budget(scene->budget());  // mesh_desc checks the new mesh against it
    auto m = std::make_shared<const lucent::MeshDesc>(lucent::capi::mesh_desc(data, int(scene->materials.size())));
    scene->meshes.push_back(std::move(m));
    scene->edited();
    if (out_mesh) *out_mesh = int32_t(scene->meshes.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_update_mesh(LucentScene* scene, int32_t mesh, const LucentMeshData* data) {
  return on_scene(scene, [&] {
    if (!live_mesh(*scene, mesh)) return fail(kBad, no_such("mesh", mesh, scene->meshes.size()));
    lucent::MemoryBudgetScope budget(scene->budget());
    auto m = std::make_shared<const lucent::MeshDesc>(lucent::capi::mesh_desc(data, int(scene->materials.size())));
    scene->meshes[size_t(mesh)] = std::move(m);
    scene->edited();
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_remove_mesh(LucentScene* scene, int32_t mesh) {
  return on_scene(scene, [&] {
    if (!live_mesh(*scene, mesh)) return fail(kBad, no_such("mesh", mesh, scene->meshes.size()));
    scene->meshes[size_t(mesh)].reset();
    for (auto& inst : scene->instances)
      if (inst && inst->mesh == mesh) inst.reset();
    scene->edited();
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_instance(LucentScene* scene, int32_t mesh, const float matrix[16],
                                       int32_t* out_instance) {
  return on_scene(scene, [&] {
    if (!live_mesh(*scene, mesh)) return fail(kBad, no_such("mesh", mesh, scene->meshes.size()));
    lucent::capi::InstanceRecord r{mesh, transform(matrix)};
    if (scene->materials.empty()) return fail(kBad, "add a material before placing meshes (instances use material 0)");
    if (scene->instances.size() >= size_t(INT32_MAX)) return fail(kBad, "too many instances");
    scene->instances.emplace_back(r);
    scene->edited();
    if (out_instance) *out_instance = int32_t(scene->instances.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_set_instance_matrix(LucentScene* scene, int32_t instance, const float matrix[16]) {
  return on_scene(scene, [&] {
    if (instance < 0 || size_t(instance) >= scene->instances.size() || !scene->instances[size_t(instance)])
      return fail(kBad, no_such("instance", instance, scene->instances.size()));
    scene->instances[size_t(instance)]->transform = transform(matrix);
    scene->edited();
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_remove_instance(LucentScene* scene, int32_t instance) {
  return on_scene(scene, [&] {
    if (instance < 0 || size_t(instance) >= scene->instances.size() || !scene->instances[size_t(instance)])
      return fail(kBad, no_such("instance", instance, scene->instances.size()));
    scene->instances[size_t(instance)].reset();
    scene->edited();
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_light(LucentScene* scene, const LucentLight* l, int32_t* out_light) {
  return on_scene(scene, [&] {
    lucent::PhysicalLightDesc p = light_desc(l);
    if (scene->lights.size() >= size_t(INT32_MAX)) return fail(kBad, "too many lights");
    scene->lights.emplace_back(std::move(p));
    scene->edited();
    if (out_light) *out_light = int32_t(scene->lights.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_update_light(LucentScene* scene, int32_t index, const LucentLight* l) {
  return on_scene(scene, [&] {
    if (index < 0 || size_t(index) >= scene->lights.size() || !scene->lights[size_t(index)])
      return fail(kBad, no_such("light", index, scene->lights.size()));
    scene->lights[size_t(index)] = light_desc(l);
    scene->edited();
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_remove_light(LucentScene* scene, int32_t index) {
  return on_scene(scene, [&] {
    if (index < 0 || size_t(index) >= scene->lights.size() || !scene->lights[size_t(index)])
      return fail(kBad, no_such("light", index, scene->lights.size()));
    scene->lights[size_t(index)].reset();
    scene->edited();
    return LUCENT_OK;
  });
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
    scene->base.environment.assign(1, e);
    scene->world_texture = -1;
    scene->world_decoded.reset();
    scene->edited();
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_set_world_texture(LucentScene* scene, int32_t texture, float strength,
                                            const float rotation[9]) {
  return on_scene(scene, [&] {
    if (texture < 0 || size_t(texture) >= scene->textures.size())
      return fail(kBad, no_such("texture", texture, scene->textures.size()));
    if (!std::isfinite(strength) || strength < 0.0f) return fail(kBad, "strength must be finite and not negative");
    lucent::EnvironmentDesc e;
    e.color = lucent::Color(1.0);
    e.strength = strength;
    if (rotation) {
      if (!finite(rotation, 9)) return fail(kBad, "rotation must be finite");
      lucent::Mat4 m(1.0);  // world to map, row-major in the call
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m[c][r] = rotation[3 * r + c];
      e.transform = lucent::Transform::from_matrix(m).inverse();  // map to world
    }
    const lucent::ImageDesc& im = *scene->textures[size_t(texture)];
    std::shared_ptr<const lucent::ImageDesc> decoded;
    if (!im.linear) {
      // Stored sRGB-encoded (an 8-bit image, say): the world is radiance, as floats.
      auto d = std::make_shared<lucent::ImageDesc>(im);
      std::vector<float> values(im.pixels.size());
      for (size_t i = 0; i < values.size(); ++i) {
        float v = im.pixels[i];
        if (d->channels == 4 && i % 4 == 3) {
          values[i] = v;  // alpha stays
          continue;
        }
        values[i] = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
      }
      d->pixels = std::move(values);
      d->linear = true;
      decoded = d;
    }
    scene->base.environment.assign(1, e);
    scene->world_texture = texture;
    scene->world_decoded = std::move(decoded);
    scene->edited();
    return LUCENT_OK;
  });
}

void lucent_scene_release(LucentScene* scene) { delete scene; }

}  // extern "C"
