// The C++ twins of the hand-written reference .pov files in this folder.
#pragma once

#include <vector>

#include "reference/builtin_scenes.h"

namespace lucent {

// Every reference scene, in a stable order.
std::vector<BuiltinScene> reference_scene_list();

}  // namespace lucent
