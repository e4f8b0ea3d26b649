// Scene: the render-ready, immutable form of a SceneDesc, and the only thing
// integrators see. Its query interface has two phases: intersect() finds the
// nearest hit cheaply; surface() computes full surface data for that one hit.
#pragma once

#include <memory>
#include <vector>

#include "core/accel/accelerator.h"
#include "core/geometry/solid.h"
#include "core/lights/light.h"
#include "core/materials/material.h"
#include "core/scene/scene_desc.h"

namespace lucent {

// Full data at a hit, computed only for the hit that won.
struct SurfacePoint {
  Vec3 point{0.0};
  Vec3 normal{0.0};            // unit shading normal, outward of the solid
  Vec3 geometric_normal{0.0};  // unit geometric normal, outward (spawned rays offset along it)
  Vec2 uv{0.0};  // analytic shapes: only when the material uses uv
  const Material* material = nullptr;
  int object = -1;
  bool on_mesh = false;  // float triangle hit (offset in float ULPs) or analytic (double)
};

// The render-ready sky_sphere (pigments outermost last, as in SkySphereDesc).
struct SkySphere {
  std::vector<Pigment> pigments;
  Color emission{1.0};
  Transform transform;
};

struct SceneObject {
  std::string name;
  int material = -1;  // the object's own (root) material
  ObjectFlags flags;
  SourceLoc loc;
};

class Scene {
 public:
  // Builds the render-ready scene; throws Error with the source location of
  // whatever in `desc` is malformed.
  static std::unique_ptr<Scene> build(const SceneDesc& desc);
  ~Scene();

  bool intersect(const Ray& ray, double tmax, RayKind kind, AccelHit& hit) const {
    return accel_->intersect(ray, tmax, kind, hit);
  }
  bool occluded(const Ray& ray, double tmax, RayKind kind) const {
    return accel_->occluded(ray, tmax, kind);
  }
  SurfacePoint surface(const Ray& ray, const AccelHit& hit) const;
  // True when no material can let light through (shadow rays need no filtering).
  bool all_opaque() const { return all_opaque_; }
  // True when p is inside the solid of object `object` (false for meshes).
  bool inside_object(int object, const Vec3& p) const;
  // World bounds of object `object` (infinite for unbounded solids).
  Bounds object_bounds(int object) const;

  const CameraDesc& camera() const { return camera_; }
  const GlobalSettings& globals() const { return globals_; }
  const std::vector<Light>& lights() const { return lights_; }
  const std::vector<SceneObject>& objects() const { return objects_; }
  const SkySphere* sky_sphere() const { return sky_.get(); }
  const std::vector<FogDesc>& fogs() const { return fogs_; }
  const Material& object_material(int object) const {
    return materials_[size_t(objects_[size_t(object)].material)];
  }

 private:
  Scene() = default;
  friend class SceneBuilder;

  struct Instance {
    int mesh;
    int object;
    int material;  // object-level material (triangle materials override)
    Transform to_world;
  };

  CameraDesc camera_;
  GlobalSettings globals_;
  std::vector<Light> lights_;
  std::vector<Material> materials_;  // the last one is the default material
  std::vector<MeshDesc> meshes_;
  std::vector<Instance> instances_;
  std::vector<SceneObject> objects_;
  std::vector<std::unique_ptr<Solid>> solids_;  // per object; null for meshes
  std::unique_ptr<Accelerator> accel_;
  std::unique_ptr<SkySphere> sky_;
  std::vector<FogDesc> fogs_;
  bool all_opaque_ = true;
};

}  // namespace lucent
