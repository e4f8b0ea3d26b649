// C++ twin of reference/scenes/checker_mirror.pov: a checker floor in a
// corridor of two facing mirror walls, two coloured spheres and a mirror ball.
// One builder per max_trace_level (the .pov's `Declare=Depth=N`), 1 to 6.
#include "reference/scenes/reference_scenes.h"
#include "reference/scenes/twin_helpers.h"

namespace lucent {

using namespace twin;

SceneDesc make_checker_mirror_scene(int depth) {
  SceneDesc s = begin_scene(
      "reference/scenes/checker_mirror.pov (Declare=Depth=" + std::to_string(depth) + ")",
      camera({0.4, 1.3, -4}, {-0.2, 0.9, 6}, 64.0), {0.3, 0.45, 0.8}, depth);
  s.globals.adc_bailout = 1.0 / 255.0;

  s.lights.push_back(point_light({0.5, 8, -3}, {1, 1, 1}));

  // Checker floor, 0.8-unit squares, offset so y = 0 lies mid-square.
  int floor = add_material(
      s, "checker floor",
      checker({0.9, 0.9, 0.85}, {0.15, 0.15, 0.2}, chain({translate({0, 0.5, 0}), scale(0.8)})),
      Finish().ambient(0.1).diffuse(0.7));
  s.objects.push_back(object("floor", pov_plane({0, 1, 0}, 0), floor));

  // Two facing mirror walls, slightly tinted.
  int left_mirror = add_material(s, "left mirror", rgb({0.2, 0.25, 0.2}),
                                 Finish().ambient(0.05).diffuse(0.1).reflection({0.85, 0.9, 0.85}));
  s.objects.push_back(object("left wall", BoxDesc{{-1.8, 0, -6}, {-1.6, 2.4, 30}}, left_mirror));
  int right_mirror =
      add_material(s, "right mirror", rgb({0.25, 0.2, 0.2}),
                   Finish().ambient(0.05).diffuse(0.1).reflection({0.9, 0.85, 0.85}));
  s.objects.push_back(object("right wall", BoxDesc{{1.6, 0, -6}, {1.8, 2.4, 30}}, right_mirror));

  int red = add_material(s, "red", rgb({0.85, 0.15, 0.1}),
                         Finish().ambient(0.1).diffuse(0.7).phong(0.6).phong_size(50));
  s.objects.push_back(object("red sphere", SphereDesc{{-0.6, 0.6, 2.5}, 0.6}, red));
  int blue = add_material(s, "blue", rgb({0.1, 0.3, 0.9}),
                          Finish().ambient(0.1).diffuse(0.7).phong(0.6).phong_size(50));
  s.objects.push_back(object("blue sphere", SphereDesc{{0.7, 0.5, 5.5}, 0.5}, blue));

  // A mirror ball further down.
  int ball = add_material(
      s, "mirror ball", rgb({0.8, 0.8, 0.8}),
      Finish().ambient(0.02).diffuse(0.05).reflection(Color(0.9)).specular(0.6).roughness(0.01));
  s.objects.push_back(object("mirror ball", SphereDesc{{-0.3, 0.7, 9}, 0.7}, ball));
  return s;
}

SceneDesc make_checker_mirror_d1_scene() {
  return make_checker_mirror_scene(1);
}
SceneDesc make_checker_mirror_d2_scene() {
  return make_checker_mirror_scene(2);
}
SceneDesc make_checker_mirror_d3_scene() {
  return make_checker_mirror_scene(3);
}
SceneDesc make_checker_mirror_d4_scene() {
  return make_checker_mirror_scene(4);
}
SceneDesc make_checker_mirror_d5_scene() {
  return make_checker_mirror_scene(5);
}
SceneDesc make_checker_mirror_d6_scene() {
  return make_checker_mirror_scene(6);
}

}  // namespace lucent
