// Scene: the render-ready, immutable form of a SceneDesc, and the only thing
// integrators see. Its query interface has two phases: intersect() finds the
// nearest hit cheaply; surface() computes full surface data for that one hit.
#pragma once

#include <memory>
#include <vector>

#include "core/accel/accelerator.h"
#include "core/geometry/solid.h"
#include "core/lights/environment.h"
#include "core/lights/light.h"
#include "core/lights/physical_light.h"
#include "core/materials/image_texture.h"
#include "core/materials/material.h"
#include "core/desc/scene_desc.h"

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
  // Meshes only (zero / absent otherwise): the second uv set, the vertex
  // colour (white without COLOR_0), the world tangent (w = bitangent sign; w
  // = 0 when the mesh has none), and which instance and triangle was hit.
  Vec2 uv1{0.0};
  Vec4 color{1.0};
  Vec4 tangent{0.0};
  int instance = -1;
  uint32_t triangle = 0;
};

// A triangle whose material emits (glTF emissive meshes as area lights), in
// world space.
struct EmissiveTriangle {
  Vec3 p0, p1, p2;
  Vec3 normal;        // unit front-face normal (the mesh's counter-clockwise side)
  double area = 0.0;
  Color emission{0.0};  // factor * strength (an emissive texture modulates it)
  const PbrMaterialDesc* material = nullptr;
  Vec2 uv[3];   // TEXCOORD_0 at the corners (for an emissive texture)
  Vec2 uv1[3];  // TEXCOORD_1
  bool double_sided = false;
  int instance = -1;
  uint32_t triangle = 0;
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
  // Any hit on an object whose every material is opaque (see-through objects
  // are skipped).
  bool occluded_by_opaque(const Ray& ray, double tmax, RayKind kind) const {
    return accel_->occluded(ray, tmax, kind, true);
  }
  SurfacePoint surface(const Ray& ray, const AccelHit& hit) const;
  // Analytic solids in the accelerator (each member of a split union counts).
  size_t accelerator_entries() const { return accel_->solid_count(); }
  // True when no material can let light through (shadow rays need no filtering).
  bool all_opaque() const { return all_opaque_; }
  // True when a shadow ray may ask occluded_by_opaque() before walking the
  // see-through objects: some material lets light through, no mesh does
  // (there are none), and no ray can meet 256 see-through surfaces.
  bool opaque_first_shadows() const { return opaque_first_shadows_; }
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
  // The physically based side (empty for POV-Ray scenes).
  const std::vector<PhysicalLight>& physical_lights() const { return physical_lights_; }
  const Environment* environment() const { return environment_.get(); }
  const std::vector<EmissiveTriangle>& emitters() const { return emitters_; }
  // Index into emitters() of a mesh triangle, or -1 when it does not emit.
  int emitter_index(int instance, uint32_t triangle) const;
  // The sampling-ready texture of image `image` (sRGB-decoded or linear), or
  // null when no material uses it that way.
  const ImageTexture* texture(int image, bool srgb) const {
    if (image < 0 || size_t(image) >= srgb_textures_.size()) return nullptr;
    int t = (srgb ? srgb_textures_ : linear_textures_)[size_t(image)];
    return t < 0 ? nullptr : &textures_[size_t(t)];
  }
  // Centre and radius of a sphere around all bounded geometry.
  Vec3 bounds_center() const { return bounds_center_; }
  double bounds_radius() const { return bounds_radius_; }
  // True when some material is physically based (glTF).
  bool has_pbr() const { return has_pbr_; }
  // What needs the path tracer (scene_features.h), recorded when built.
  const std::vector<std::string>& path_features() const { return path_features_; }

  // Every material (objects' and mesh triangles'; the default one last).
  const std::vector<Material>& materials() const { return materials_; }
  const Material& object_material(int object) const {
    return materials_[size_t(objects_[size_t(object)].material)];
  }

 private:
  Scene() = default;
  friend class SceneBuilder;
  friend void build_physical_side(const SceneDesc& desc, Scene& scene);  // scene_builder_pbr.cpp

  struct Instance {
    int mesh;
    int object;
    int material;  // object-level material (triangle materials override)
    Transform to_world;
    int first_emitter = -1;  // emitters of this instance: emitter_lookup_ from here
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
  bool opaque_first_shadows_ = false;
  std::vector<PhysicalLight> physical_lights_;
  std::unique_ptr<Environment> environment_;
  std::vector<EmissiveTriangle> emitters_;
  std::vector<int> emitter_lookup_;  // per instance with emitters: triangle -> emitter or -1
  std::vector<ImageTexture> textures_;
  std::vector<int> srgb_textures_, linear_textures_;  // per image: index into textures_ or -1
  Vec3 bounds_center_{0.0};
  double bounds_radius_ = 1.0;
  bool has_pbr_ = false;
  std::vector<std::string> path_features_;
};

}  // namespace lucent
