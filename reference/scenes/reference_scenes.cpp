// The list of reference scenes; each scene's builder lives in its own file.
#include "reference/scenes/reference_scenes.h"

namespace lucent {

std::vector<BuiltinScene> reference_scene_list() {
  return {};
}

}  // namespace lucent
