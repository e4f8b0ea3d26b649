// The C ABI's scene-building verbs: a scene made from the caller's arrays
// (camera, physically based materials, meshes, instances, lights, world).
// Everything is validated before it is copied: null pointers, counts,
// indices out of range, NaN and infinities give LUCENT_ERROR_INVALID_ARGUMENT.
#include <cmath>

#include "capi/capi_internal.h"

namespace {

using lucent::capi::fail;
using lucent::capi::guarded;
using lucent::Vec3;

constexpr LucentStatus kBad = LUCENT_ERROR_INVALID_ARGUMENT;

bool finite(const float* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

Vec3 vec3(const float* v) { return Vec3(v[0], v[1], v[2]); }

}  // namespace

extern "C" {

LucentStatus lucent_scene_create(LucentScene** out) {
  if (!out) return fail(kBad, "out_scene is null");
  *out = nullptr;
  return guarded(kBad, [&] {
    auto s = std::make_unique<LucentScene>();
    lucent::SceneDesc& d = s->desc_for_edit();
    d.source = "C ABI";
    d.camera.direction = Vec3(0, 0, -1);  // glTF's convention until set
    *out = s.release();
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_set_camera(LucentScene* scene, const float position[3], const float forward[3],
                                     const float up[3], float yfov, float aspect) {
  if (!scene || !position || !forward || !up) return fail(kBad, "scene, position, forward and up must not be null");
  if (!finite(position, 3) || !finite(forward, 3) || !finite(up, 3) || !std::isfinite(yfov) || !std::isfinite(aspect))
    return fail(kBad, "camera values must be finite");
  if (!(yfov > 0.0f && yfov < 3.14f) || !(aspect > 0.0f)) return fail(kBad, "yfov must be in (0, pi) and aspect > 0");
  Vec3 f = vec3(forward), u = vec3(up);
  Vec3 right = glm::cross(f, u);
  if (!(glm::length(f) > 0.0) || !(glm::length(right) > 0.0))
    return fail(kBad, "forward must be non-zero and not parallel to up");
  return guarded(kBad, [&] {
    lucent::CameraDesc& c = scene->desc_for_edit().camera;
    f = glm::normalize(f);
    right = glm::normalize(right);
    Vec3 true_up = glm::cross(right, f);
    double h = 2.0 * std::tan(double(yfov) * 0.5);
    c.kind = lucent::CameraDesc::Kind::Perspective;
    c.location = vec3(position);
    c.direction = f;
    c.up = true_up * h;
    c.right = right * (h * double(aspect));
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_material(LucentScene* scene, const LucentPbrMaterial* m, int32_t* out_index) {
  if (!scene || !m) return fail(kBad, "scene and material must not be null");
  if (!finite(m->base_color, 4) || !finite(m->emission, 3) || !std::isfinite(m->metallic) ||
      !std::isfinite(m->roughness) || !std::isfinite(m->emission_strength) ||
      !std::isfinite(m->transmission) || !std::isfinite(m->ior))
    return fail(kBad, "material values must be finite");
  if (m->emission_strength < 0.0f || m->emission[0] < 0.0f || m->emission[1] < 0.0f || m->emission[2] < 0.0f)
    return fail(kBad, "emission must not be negative");
  return guarded(kBad, [&] {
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

LucentStatus lucent_scene_add_mesh(LucentScene* scene, const float* positions, const float* normals,
                                   const float* uvs, size_t vertex_count, const uint32_t* indices,
                                   const int32_t* materials, size_t triangle_count, int32_t* out_mesh) {
  if (!scene || !positions || !indices) return fail(kBad, "scene, positions and indices must not be null");
  if (vertex_count == 0 || triangle_count == 0) return fail(kBad, "a mesh needs vertices and triangles");
  if (vertex_count > (size_t(1) << 31) || triangle_count > (size_t(1) << 31))
    return fail(kBad, "a mesh may have at most 2^31 vertices and triangles");
  if (!finite(positions, vertex_count * 3)) return fail(kBad, "positions must be finite");
  if (normals && !finite(normals, vertex_count * 3)) return fail(kBad, "normals must be finite");
  if (uvs && !finite(uvs, vertex_count * 2)) return fail(kBad, "uvs must be finite");
  for (size_t i = 0; i < triangle_count * 3; ++i)
    if (indices[i] >= vertex_count)
      return fail(kBad, "index " + std::to_string(i) + " is " + std::to_string(indices[i]) +
                            ", but the mesh has " + std::to_string(vertex_count) + " vertices");
  return guarded(kBad, [&] {
    lucent::SceneDesc& d = scene->desc_for_edit();
    int material_count = int(d.materials.size());
    lucent::MeshDesc m;
    m.positions.resize(vertex_count);
    for (size_t i = 0; i < vertex_count; ++i) m.positions[i] = vec3(positions + 3 * i);
    if (normals) {
      m.normals.resize(vertex_count);
      for (size_t i = 0; i < vertex_count; ++i) m.normals[i] = vec3(normals + 3 * i);
    }
    if (uvs) {
      m.uvs.resize(vertex_count);
      for (size_t i = 0; i < vertex_count; ++i) m.uvs[i] = lucent::Vec2(uvs[2 * i], 1.0 - uvs[2 * i + 1]);
    }
    m.indices.assign(indices, indices + triangle_count * 3);
    if (materials) {
      m.triangle_materials.assign(materials, materials + triangle_count);
      for (size_t t = 0; t < triangle_count; ++t)
        if (materials[t] < 0 || materials[t] >= material_count)
          return fail(kBad, "triangle " + std::to_string(t) + " has material " + std::to_string(materials[t]) +
                                ", but the scene has " + std::to_string(material_count));
    }
    d.meshes.push_back(std::move(m));
    if (out_mesh) *out_mesh = int32_t(d.meshes.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_instance(LucentScene* scene, int32_t mesh, const float matrix[16]) {
  if (!scene || !matrix) return fail(kBad, "scene and matrix must not be null");
  if (!finite(matrix, 16)) return fail(kBad, "the matrix must be finite");
  return guarded(kBad, [&] {
    lucent::SceneDesc& d = scene->desc_for_edit();
    if (mesh < 0 || size_t(mesh) >= d.meshes.size())
      return fail(kBad, "mesh " + std::to_string(mesh) + " does not exist (the scene has " +
                            std::to_string(d.meshes.size()) + ")");
    lucent::Mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = matrix[4 * c + r];
    lucent::ObjectDesc o;
    o.shape = lucent::MeshRefDesc{mesh};
    o.transform = lucent::Transform::from_matrix(m);  // a singular matrix is an Error
    if (d.materials.empty()) return fail(kBad, "add a material before placing meshes (instances use material 0)");
    o.material = 0;
    d.objects.push_back(std::move(o));
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_light(LucentScene* scene, const LucentLight* l) {
  if (!scene || !l) return fail(kBad, "scene and light must not be null");
  if (!lucent::capi::in(l->kind, 0, 2)) return fail(kBad, "light kind must be 0, 1 or 2");
  if (!finite(l->position, 3) || !finite(l->direction, 3) || !finite(l->intensity, 3) ||
      !std::isfinite(l->radius) || !std::isfinite(l->angle) || !std::isfinite(l->inner_cone) ||
      !std::isfinite(l->outer_cone))
    return fail(kBad, "light values must be finite");
  return guarded(kBad, [&] {
    lucent::PhysicalLightDesc p;
    p.kind = static_cast<lucent::PhysicalLightDesc::Kind>(l->kind);
    p.position = vec3(l->position);
    p.direction = vec3(l->direction);
    p.intensity = vec3(l->intensity);
    p.radius = l->radius;
    p.angle = l->angle;
    p.inner_cone = l->inner_cone;
    p.outer_cone = l->outer_cone;
    lucent::PhysicalLight check(p);  // throws on negative or degenerate values
    scene->desc_for_edit().physical_lights.push_back(p);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_set_world(LucentScene* scene, const float color[3], float strength) {
  if (!scene || !color) return fail(kBad, "scene and color must not be null");
  if (!finite(color, 3) || !std::isfinite(strength) || strength < 0.0f || color[0] < 0.0f ||
      color[1] < 0.0f || color[2] < 0.0f)
    return fail(kBad, "world colour and strength must be finite and not negative");
  return guarded(kBad, [&] {
    lucent::EnvironmentDesc e;
    e.color = vec3(color);
    e.strength = strength;
    lucent::SceneDesc& d = scene->desc_for_edit();
    d.environment.assign(1, e);
    return LUCENT_OK;
  });
}

}  // extern "C"
