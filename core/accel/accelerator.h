// Accelerator: nearest-hit queries over the scene's geometry, on Embree.
// Bounded analytic solids (shapes and CSG trees) are Embree user geometry,
// intersected in double precision from the double ray; triangle meshes are
// native Embree triangles, placed by instances, so one mesh placed many times
// is stored once; unbounded solids (planes, inverses) are tested apart, as
// POV-Ray does with infinite objects. Only this folder includes Embree.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry/solid.h"
#include "core/math/ray.h"
#include "core/math/types.h"

namespace lucent {

// Radiosity: POV-Ray's radiosity gather rays (no_radiosity objects hide from them).
enum class RayKind : uint8_t { Camera = 0, Reflected = 1, Refracted = 2, Shadow = 3, Radiosity = 4 };

// Bit (1 << RayKind) set: the object is invisible to rays of that kind
// (no_image, no_reflection, no_shadow, no_radiosity).
using RayKindMask = uint8_t;
inline constexpr RayKindMask ray_kind_bit(RayKind k) { return RayKindMask(1u << unsigned(k)); }

struct AccelSolid {
  const Solid* solid = nullptr;
  int object = -1;
  RayKindMask invisible_to = 0;
  bool see_through = false;  // some material lets light through (skipped by opaque-only queries)
  // Declaration order: of two crossings at exactly the same distance, the
  // entry with the lower order wins (as POV-Ray's first-declared object).
  int order = 0;
};

// Triangle data stays owned by the caller and must outlive the accelerator.
struct AccelMesh {
  const std::vector<Vec3>* positions = nullptr;
  const std::vector<uint32_t>* indices = nullptr;
};

struct AccelMeshInstance {
  int mesh = -1;
  Mat4 to_world{1.0};
  int object = -1;
  RayKindMask invisible_to = 0;
};

// The cheap first phase of a hit: which object, where along the ray, and the
// little each kind of geometry needs to compute full surface data later.
struct AccelHit {
  double t = kInfinity;
  int object = -1;
  SurfaceHit solid_hit{};  // analytic solids
  int instance = -1;       // meshes: index into the instance list
  uint32_t triangle = 0;
  double u = 0.0, v = 0.0;  // barycentrics of vertices 1 and 2

  bool is_mesh() const { return instance >= 0; }
};

class Accelerator {
 public:
  Accelerator(std::vector<AccelSolid> solids, std::vector<AccelMesh> meshes,
              std::vector<AccelMeshInstance> instances);
  ~Accelerator();
  Accelerator(const Accelerator&) = delete;
  Accelerator& operator=(const Accelerator&) = delete;

  // Nearest hit with 0 < t < tmax for a ray of the given kind. Thread-safe.
  bool intersect(const Ray& ray, double tmax, RayKind kind, AccelHit& hit) const;

  // Any hit with 0 < t < tmax for a ray of the given kind (cheaper: no
  // nearest-hit search). `opaque_only`: solids marked see_through are
  // skipped (meshes are always tested). Thread-safe.
  bool occluded(const Ray& ray, double tmax, RayKind kind, bool opaque_only = false) const;

  // How many solids it holds (bounded and unbounded; a split union counts
  // each member).
  size_t solid_count() const;

 private:
  // Bounded solids by a loop over their boxes (small scenes, no meshes).
  bool intersect_linear(const Ray& ray, double tmax, RayKind kind, AccelHit& hit) const;
  // The unbounded solids, after `hit` (found or not) from the bounded ones.
  bool intersect_unbounded(const Ray& ray, double tmax, RayKind kind, bool found,
                           AccelHit& hit) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lucent
