// The built-in default scene: an homage to Whitted's 1980 image (a checkered
// plane, a mirror sphere, a glass sphere, a point light and a sky colour).
#pragma once

#include "core/desc/scene_desc.h"

namespace lucent {

SceneDesc make_demo_scene();

}  // namespace lucent
