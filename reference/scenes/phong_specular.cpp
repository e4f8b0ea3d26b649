// C++ twin of reference/scenes/phong_specular.pov: five spheres with phong,
// tight phong, specular, brilliance and metallic highlights, two lights.
#include "reference/scenes/reference_scenes.h"
#include "reference/scenes/twin_helpers.h"

namespace lucent {

using namespace twin;

SceneDesc make_phong_specular_scene() {
  SceneDesc s = begin_scene("reference/scenes/phong_specular.pov",
                            camera({0, 2.6, -9.5}, {0, 0.7, 0}, 52.0), {0.04, 0.05, 0.09}, 5);
  s.globals.ambient_light = Color(1.0);

  s.lights.push_back(point_light({-6, 9, -7}, {1, 1, 1}));
  s.lights.push_back(point_light({8, 3.5, -3}, {0.55, 0.5, 0.45}));

  // The floor: matte, grey.
  int floor =
      add_material(s, "floor", rgb({0.45, 0.45, 0.42}), Finish().ambient(0.08).diffuse(0.7));
  s.objects.push_back(object("floor", pov_plane({0, 1, 0}, 0), floor));

  // 1. Broad phong highlight on red.
  int red = add_material(s, "red phong", rgb({0.8, 0.08, 0.06}),
                         Finish().ambient(0.1).diffuse(0.6).phong(0.9).phong_size(12));
  s.objects.push_back(object("phong", SphereDesc{{-3.2, 0.75, 0}, 0.75}, red));

  // 2. Tight phong highlight on green.
  int green = add_material(s, "green tight phong", rgb({0.1, 0.6, 0.15}),
                           Finish().ambient(0.1).diffuse(0.6).phong(1.0).phong_size(250));
  s.objects.push_back(object("tight phong", SphereDesc{{-1.6, 0.75, 0.6}, 0.75}, green));

  // 3. Specular (Blinn) highlight on blue.
  int blue = add_material(s, "blue specular", rgb({0.1, 0.2, 0.85}),
                          Finish().ambient(0.1).diffuse(0.6).specular(0.8).roughness(0.02));
  s.objects.push_back(object("specular", SphereDesc{{0, 0.75, 0}, 0.75}, blue));

  // 4. High brilliance on white, plus a soft specular.
  int white =
      add_material(s, "white brilliance", rgb({0.9, 0.9, 0.88}),
                   Finish().ambient(0.05).diffuse(0.9).brilliance(6).specular(0.3).roughness(0.1));
  s.objects.push_back(object("brilliance", SphereDesc{{1.6, 0.75, 0.6}, 0.75}, white));

  // 5. Metallic gold: highlights tinted by the pigment.
  int gold = add_material(s, "gold metallic", rgb({0.9, 0.62, 0.15}),
                          Finish()
                              .ambient(0.1)
                              .diffuse(0.5)
                              .brilliance(2)
                              .phong(0.9)
                              .phong_size(60)
                              .specular(0.5)
                              .roughness(0.01)
                              .metallic(1));
  s.objects.push_back(object("metallic", SphereDesc{{3.2, 0.75, 0}, 0.75}, gold));
  return s;
}

}  // namespace lucent
