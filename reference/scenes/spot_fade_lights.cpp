// C++ twin of reference/scenes/spot_fade_lights.pov: two spotlights (soft and
// hard-edged), a fading blue point light and a shadowless parallel fill light
// over a floor, a back wall, a sphere, a box and a cylinder.
#include "reference/scenes/reference_scenes.h"
#include "reference/scenes/twin_helpers.h"

namespace lucent {

using namespace twin;

SceneDesc make_spot_fade_lights_scene() {
  SceneDesc s = begin_scene("reference/scenes/spot_fade_lights.pov",
                            camera({0, 4, -9}, {0, 0.8, 0}, 55.0), {0, 0, 0}, 5);
  s.globals.ambient_light = Color(0.3);

  // Soft white spot from above, with tightness.
  s.lights.push_back(spot_light({-1, 7, -2}, {1, 1, 0.95}, {-1.2, 0, 0.8}, 12, 22, 8));
  // Hard-edged orange spot from the right, aimed at the back wall.
  s.lights.push_back(spot_light({5, 3, -3}, {1, 0.55, 0.15}, {1.5, 1.2, 4}, 8, 10, 0));
  // Blue point light near the floor, fading with distance.
  LightDesc fading = point_light({2.6, 0.6, -1.2}, {0.3, 0.5, 1.0});
  fading.fade_distance = 1.2;
  fading.fade_power = 2;
  s.lights.push_back(fading);
  // Faint parallel fill light, casting no shadows.
  LightDesc fill = parallel_light({-10, 10, -10}, Color(0.08), {0, 0, 0});
  fill.shadowless = true;
  s.lights.push_back(fill);

  // Floor and back wall.
  int floor =
      add_material(s, "floor", rgb({0.75, 0.75, 0.72}), Finish().ambient(0.05).diffuse(0.8));
  s.objects.push_back(object("floor", pov_plane({0, 1, 0}, 0), floor));
  int wall = add_material(s, "wall", rgb({0.7, 0.72, 0.75}), Finish().ambient(0.05).diffuse(0.8));
  s.objects.push_back(object("back wall", pov_plane({0, 0, -1}, -4.5), wall));

  int white = add_material(s, "white", rgb({0.9, 0.9, 0.9}),
                           Finish().ambient(0.05).diffuse(0.7).phong(0.7).phong_size(80));
  s.objects.push_back(object("sphere", SphereDesc{{-1.2, 0.8, 0.8}, 0.8}, white));
  int green = add_material(s, "green", rgb({0.3, 0.8, 0.35}), Finish().ambient(0.05).diffuse(0.7));
  s.objects.push_back(object("box", BoxDesc{{0.4, 0, 0.5}, {1.6, 1.4, 1.7}}, green));
  int cream = add_material(s, "cream", rgb({0.95, 0.85, 0.6}),
                           Finish().ambient(0.05).diffuse(0.7).specular(0.4).roughness(0.03));
  s.objects.push_back(
      object("cylinder", CylinderDesc{{2.2, 0, -0.6}, {2.2, 1.8, -0.6}, 0.3}, cream));
  return s;
}

}  // namespace lucent
