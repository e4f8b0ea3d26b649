// Scene queries: the second phase of a hit (full surface data) and the
// inside test used to find which interiors contain the camera.
#include "core/scene/scene.h"

namespace lucent {

Scene::~Scene() = default;

SurfacePoint Scene::surface(const Ray& ray, const AccelHit& hit) const {
  SurfacePoint sp;
  sp.object = hit.object;
  if (!hit.is_mesh()) {
    const SurfaceHit& sh = hit.solid_hit;
    sp.point = ray.at(hit.t);
    sp.normal = sh.leaf->world_normal(sp.point, sh);
    sp.geometric_normal = sp.normal;
    sp.material = &materials_[size_t(sh.leaf->material())];
    if (sp.material->uses_uv) sp.uv = sh.leaf->uv(sp.point, sh);
    return sp;
  }
  const Instance& inst = instances_[size_t(hit.instance)];
  const MeshDesc& mesh = meshes_[size_t(inst.mesh)];
  uint32_t i0 = mesh.indices[3 * hit.triangle], i1 = mesh.indices[3 * hit.triangle + 1],
           i2 = mesh.indices[3 * hit.triangle + 2];
  double u = hit.u, v = hit.v, w = 1.0 - u - v;
  const Vec3 &p0 = mesh.positions[i0], &p1 = mesh.positions[i1], &p2 = mesh.positions[i2];
  sp.on_mesh = true;
  sp.point = inst.to_world.point(w * p0 + u * p1 + v * p2);
  sp.instance = hit.instance;
  sp.triangle = hit.triangle;
  // The front face is counter-clockwise in the mesh's own space. The normal
  // transform (inverse transpose) keeps that side under a mirroring
  // transform, which is glTF's rule (clockwise in world space when the
  // determinant is negative).
  sp.geometric_normal = glm::normalize(inst.to_world.normal(glm::cross(p1 - p0, p2 - p0)));
  sp.normal = sp.geometric_normal;
  if (!mesh.normals.empty()) {
    Vec3 n = w * mesh.normals[i0] + u * mesh.normals[i1] + v * mesh.normals[i2];
    Vec3 wn = inst.to_world.normal(n);
    double len = glm::length(wn);
    if (len > 0.0) sp.normal = wn / len;
  }
  if (!mesh.uvs.empty()) sp.uv = w * mesh.uvs[i0] + u * mesh.uvs[i1] + v * mesh.uvs[i2];
  if (!mesh.uvs1.empty()) sp.uv1 = w * mesh.uvs1[i0] + u * mesh.uvs1[i1] + v * mesh.uvs1[i2];
  if (!mesh.colors.empty()) sp.color = w * mesh.colors[i0] + u * mesh.colors[i1] + v * mesh.colors[i2];
  if (!mesh.tangents.empty()) {
    Vec4 t = w * mesh.tangents[i0] + u * mesh.tangents[i1] + v * mesh.tangents[i2];
    Vec3 wt = inst.to_world.vector(Vec3(t));
    double len = glm::length(wt);
    if (len > 0.0) sp.tangent = Vec4(wt / len, mesh.tangents[i0].w < 0.0 ? -1.0 : 1.0);
  }
  int material = inst.material;
  if (!mesh.triangle_materials.empty() && mesh.triangle_materials[hit.triangle] >= 0)
    material = mesh.triangle_materials[hit.triangle];
  sp.material = &materials_[size_t(material)];
  return sp;
}

int Scene::emitter_index(int instance, uint32_t triangle) const {
  if (instance < 0 || size_t(instance) >= instances_.size()) return -1;
  int first = instances_[size_t(instance)].first_emitter;
  if (first < 0) return -1;
  return emitter_lookup_[size_t(first) + triangle];
}

bool Scene::inside_object(int object, const Vec3& p) const {
  const auto& solid = solids_[size_t(object)];
  return solid && solid->inside(p);
}

Bounds Scene::object_bounds(int object) const {
  const auto& solid = solids_[size_t(object)];
  if (solid) return solid->bounds();
  Bounds b;
  for (const Instance& in : instances_) {
    if (in.object != object) continue;
    for (const Vec3& p : meshes_[size_t(in.mesh)].positions) b.extend(in.to_world.point(p));
  }
  return b;
}

}  // namespace lucent
