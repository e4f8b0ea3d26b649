// The list of reference scenes; each scene's builder lives in its own file.
// A name is the stem of reference/scenes/<name>.pov, except checker_mirror_dN:
// those are checker_mirror.pov rendered with `Declare=Depth=N`.
#include "reference/scenes/reference_scenes.h"

namespace lucent {

std::vector<BuiltinScene> reference_scene_list() {
  return {
      {"phong_specular", "five spheres: phong, tight phong, specular, brilliance, metallic",
       &make_phong_specular_scene},
      {"checker_mirror_d1", "checker floor between facing mirrors, max_trace_level 1",
       &make_checker_mirror_d1_scene},
      {"checker_mirror_d2", "checker floor between facing mirrors, max_trace_level 2",
       &make_checker_mirror_d2_scene},
      {"checker_mirror_d3", "checker floor between facing mirrors, max_trace_level 3",
       &make_checker_mirror_d3_scene},
      {"checker_mirror_d4", "checker floor between facing mirrors, max_trace_level 4",
       &make_checker_mirror_d4_scene},
      {"checker_mirror_d5", "checker floor between facing mirrors, max_trace_level 5",
       &make_checker_mirror_d5_scene},
      {"checker_mirror_d6", "checker floor between facing mirrors, max_trace_level 6",
       &make_checker_mirror_d6_scene},
      {"glass_tir", "glass prism with total internal reflection, absorbing glass block and ball",
       &make_glass_tir_scene},
      {"csg_difference_merge", "box minus sphere, drilled sphere, glass merge beside glass union",
       &make_csg_difference_merge_scene},
      {"spot_fade_lights", "two spotlights, a fading point light and a parallel fill light",
       &make_spot_fade_lights_scene},
      {"shapes_rotated", "box, cylinders, cones, torus and holed disc rotated and scaled",
       &make_shapes_rotated_scene},
      {"object_flags",
       "no_shadow, no_image, no_reflection, double_illuminate, emission, metallic reflection",
       &make_object_flags_scene},
      {"triangle_mesh",
       "octahedron mesh (smooth top, flat bottom) twice, triangle, smooth triangle",
       &make_triangle_mesh_scene},
      {"patterns",
       "marble, wood, granite, agate and bozo spheres on hexagons, sine-wave gradient box",
       &make_patterns_scene},
  };
}

}  // namespace lucent
