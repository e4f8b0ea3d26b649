// The registry of built-in scenes; see builtin_scenes.h. Each reference scene
// lives in reference/scenes/<name>.cpp beside its <name>.pov twin.
#include "reference/builtin_scenes.h"

#include "apps/demo_scene.h"
#include "reference/scenes/reference_scenes.h"

namespace lucent {

const std::vector<BuiltinScene>& builtin_scenes() {
  static const std::vector<BuiltinScene> scenes = [] {
    std::vector<BuiltinScene> v;
    v.push_back({"demo", "the default scene, after Whitted (1980)", &make_demo_scene, false});
    for (const BuiltinScene& s : reference_scene_list()) v.push_back(s);
    return v;
  }();
  return scenes;
}

const BuiltinScene* find_builtin_scene(std::string_view name) {
  for (const BuiltinScene& s : builtin_scenes())
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace lucent
