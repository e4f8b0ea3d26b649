// Choosing the integrator: the cheapest method that gives the scene's image.
// Whitted ray tracing gives exactly what POV-Ray-style scenes need (their
// finishes, point/spot/parallel/area lights, perfect mirrors and glass); the
// path tracer is needed for light transport Whitted cannot show: diffuse
// interreflection of physically based materials, glossy reflection,
// emissive meshes, environment light and soft lights. `explain` lists the
// features that decided, in the order found.
#pragma once

#include <string>
#include <vector>

#include "core/render/renderer.h"
#include "core/desc/scene_desc.h"

namespace lucent {

struct IntegratorChoice {
  IntegratorKind kind = IntegratorKind::Whitted;
  std::string summary;                // one line: which and why
  std::vector<std::string> features;  // the deciding features
};

class Scene;

// From the built scene (the features the builder recorded), or from a
// description not built yet (the command line's --dry-run); both give the same.
IntegratorChoice choose_integrator(const Scene& scene, IntegratorKind requested);
IntegratorChoice choose_integrator(const SceneDesc& scene, IntegratorKind requested);
IntegratorChoice choose_integrator(const std::vector<std::string>& path_features, const GlobalSettings& globals,
                                   IntegratorKind requested);

}  // namespace lucent
