// The registry of scenes built in code: the demo scene and the C++ twins of
// the hand-written reference .pov files. `lucent render --builtin NAME` and the
// reference tests find them here.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/desc/scene_desc.h"

namespace lucent {

struct BuiltinScene {
  std::string name;         // also the stem of reference/scenes/<name>.pov, when it has one
  std::string description;  // one line
  SceneDesc (*build)();
  bool has_pov_twin = true;  // false for scenes without a .pov file (the demo)
};

const std::vector<BuiltinScene>& builtin_scenes();
const BuiltinScene* find_builtin_scene(std::string_view name);

}  // namespace lucent
