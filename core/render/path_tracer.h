// PathIntegrator: unidirectional path tracing for physically based scenes
// (glTF): next-event estimation with multiple importance sampling (power
// heuristic) against BSDF sampling, Russian roulette after a minimum depth,
// separate depth limits for diffuse, glossy and transmission bounces (as
// Cycles' light paths), optional clamping of indirect samples, stochastic
// alpha (MASK and BLEND) and Beer-Lambert absorption inside
// KHR_materials_volume meshes. It sees only the Scene's queries.
#pragma once

#include "core/render/path_lights.h"
#include "core/render/ray_counters.h"
#include "core/sampling/pixel_sequence.h"
#include "core/scene/scene.h"

namespace lucent {

struct PathSettings {
  // Cycles' defaults (Light Paths panel).
  int max_bounces = 12;
  int max_diffuse = 4;
  int max_glossy = 4;
  int max_transmission = 12;
  int max_transparent = 8;  // alpha cut-outs passed through
  int rr_min_depth = 3;     // Russian roulette only after this many bounces
  double clamp_indirect = 0.0;  // 0: off; else the largest luminance an indirect sample adds
};

// A camera ray's first visible surface (after cut-outs), for the auxiliary
// passes: the point, the shading normal turned to face the ray, and the
// base colour.
struct FirstHit {
  bool hit = false;
  Vec3 point{0.0};
  Vec3 normal{0.0};
  Color albedo{0.0};
};

class PathIntegrator {
 public:
  PathIntegrator(const Scene& scene, const PathSettings& settings);

  // Radiance along a camera ray; `alpha` receives 1 when the ray met a
  // surface and 0 when it saw only the environment. The camera ray sees
  // surfaces and lights only up to `tmax` (clipping); `first`, when given,
  // receives its first visible surface.
  Color li(const Ray& ray, PixelSequence& seq, RayCounters& c, float& alpha,
           double tmax = kInfinity, FirstHit* first = nullptr) const;

 private:
  struct Vertex;
  Color direct(const Vertex& v, PixelSequence& seq, RayCounters& c) const;
  bool visible(const Vec3& from, const Vec3& wi, double distance, RayCounters& c) const;

  const Scene& scene_;
  PathSettings s_;
  LightSampler lights_;
  bool transparent_shadows_ = false;
};

}  // namespace lucent
