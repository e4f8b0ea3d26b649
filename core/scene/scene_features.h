// What in a scene needs the path tracer: physically based materials with a
// diffuse, glossy, transmissive, emissive or blended part, an environment,
// physical lights and soft lights, one line per kind of feature (the first
// example named). The builder records them in the Scene, so that the
// integrator choice (core/render/integrator_choice.h) reads the built scene.
#pragma once

#include <string>
#include <vector>

#include "core/desc/scene_desc.h"

namespace lucent {

std::vector<std::string> path_tracing_features(const SceneDesc& desc);

// A number as the feature lines write it (the shortest of ostream's forms).
std::string feature_number(double v);

}  // namespace lucent
