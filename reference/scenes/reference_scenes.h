// The C++ twins of the hand-written reference .pov files in this folder.
#pragma once

#include <vector>

#include "reference/builtin_scenes.h"

namespace lucent {

// Every reference scene, in a stable order.
std::vector<BuiltinScene> reference_scene_list();

// The twin builders, one per reference/scenes/<name>.cpp.
SceneDesc make_phong_specular_scene();
SceneDesc make_checker_mirror_scene(int depth);  // max_trace_level = depth
SceneDesc make_checker_mirror_d1_scene();
SceneDesc make_checker_mirror_d2_scene();
SceneDesc make_checker_mirror_d3_scene();
SceneDesc make_checker_mirror_d4_scene();
SceneDesc make_checker_mirror_d5_scene();
SceneDesc make_checker_mirror_d6_scene();
SceneDesc make_glass_tir_scene();
SceneDesc make_csg_difference_merge_scene();
SceneDesc make_spot_fade_lights_scene();
SceneDesc make_object_flags_scene();
SceneDesc make_shapes_rotated_scene();
SceneDesc make_triangle_mesh_scene();
SceneDesc make_patterns_scene();

}  // namespace lucent
