// C++ twin of reference/scenes/glass_tir.pov: a right-angle glass prism that
// shows the orange ball beside it by total internal reflection, a tilted glass
// block, and a thick absorbing glass sphere over a checker floor.
#include "reference/scenes/reference_scenes.h"
#include "reference/scenes/twin_helpers.h"

namespace lucent {

using namespace twin;

SceneDesc make_glass_tir_scene() {
  SceneDesc s = begin_scene("reference/scenes/glass_tir.pov",
                            camera({0, 1.9, -7}, {0, 0.8, 0}, 58.0), {0.55, 0.65, 0.8}, 10);

  s.lights.push_back(point_light({-4, 10, -6}, {1, 1, 1}));
  s.lights.push_back(point_light({6, 6, -8}, {0.35, 0.35, 0.35}));

  int floor = add_material(
      s, "checker floor",
      checker({0.95, 0.9, 0.3}, {0.15, 0.3, 0.7}, chain({translate({0.5, 0.5, 0.5}), scale(1.1)})),
      Finish().ambient(0.12).diffuse(0.75));
  s.objects.push_back(object("floor", pov_plane({0, 1, 0}, 0), floor));

  // The right-angle prism: a box cut by the vertical plane z = x.
  int prism_glass = add_material(
      s, "prism glass", rgbf({0.95, 1, 0.97}, 0.95),
      Finish().ambient(0.0).diffuse(0.0).specular(0.7).roughness(0.003).reflection(Color(0.04)),
      Interior().ior(1.5).fade_distance(2.5).fade_power(2).fade_color({0.5, 0.95, 0.75}));
  s.objects.push_back(csg("prism", CsgDesc::Op::Intersection,
                          {object("prism box", BoxDesc{{-1, 0, -1}, {1, 1.8, 1}}, -1),
                           object("prism cut", pov_plane({-1, 0, 1}, 0), -1)},
                          prism_glass,
                          chain({scale(0.9), rotate({0, -19, 0}), translate({-2.4, 0.001, 0})})));

  // An opaque ball to the prism's right, at its height.
  int orange = add_material(s, "orange", rgb({0.95, 0.45, 0.08}),
                            Finish().ambient(0.1).diffuse(0.7).phong(0.5).phong_size(40));
  s.objects.push_back(object("orange ball", SphereDesc{{0.1, 0.75, 0.85}, 0.75}, orange));

  // A glass block tilted so rays meet its side faces beyond the critical angle.
  int block_glass = add_material(
      s, "block glass", rgbf({1, 1, 1}, 0.92),
      Finish()
          .ambient(0.0)
          .diffuse(0.0)
          .specular(0.6)
          .roughness(0.005)
          .reflection(Color(0.02), Color(1.0))
          .fresnel()
          .conserve_energy(),
      Interior().ior(1.5).fade_distance(1.2).fade_power(1).fade_color({0.9, 0.5, 0.4}));
  s.objects.push_back(object("glass block", BoxDesc{{-0.8, -0.8, -0.8}, {0.8, 0.8, 0.8}},
                             block_glass,
                             chain({rotate({30, 40, 20}), translate({-0.6, 1.4, 4.2})})));

  // A thick glass sphere with exponential absorption (fade_power 1001).
  int sphere_glass = add_material(
      s, "sphere glass", rgbf({0.9, 0.95, 1}, 0.9),
      Finish()
          .ambient(0.0)
          .diffuse(0.0)
          .phong(0.8)
          .phong_size(200)
          .reflection(Color(0.03), Color(0.6))
          .falloff(3),
      Interior().ior(1.5).fade_distance(1.0).fade_power(1001).fade_color({0.3, 0.5, 0.95}));
  s.objects.push_back(object("glass sphere", SphereDesc{{2.5, 0.9, -0.4}, 0.9}, sphere_glass));
  return s;
}

}  // namespace lucent
