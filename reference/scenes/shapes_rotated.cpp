// C++ twin of reference/scenes/shapes_rotated.pov: a box, closed and open
// cylinders, closed and open cones, a torus and a holed disc under rotations
// and non-uniform scales, on a checker floor.
#include "reference/scenes/reference_scenes.h"
#include "reference/scenes/twin_helpers.h"

namespace lucent {

using namespace twin;

SceneDesc make_shapes_rotated_scene() {
  SceneDesc s = begin_scene("reference/scenes/shapes_rotated.pov",
                            camera({0, 3.6, -7.2}, {0, 0.7, 0.4}, 62.0), {0.45, 0.55, 0.7}, 5);

  s.lights.push_back(point_light({-5, 10, -8}, {1, 1, 1}));
  s.lights.push_back(point_light({7, 6, -4}, {0.3, 0.3, 0.3}));

  int floor = add_material(s, "checker floor",
                           checker({0.8, 0.8, 0.75}, {0.3, 0.32, 0.35}, translate({0.5, 0.5, 0.5})),
                           Finish().ambient(0.12).diffuse(0.7));
  s.objects.push_back(object("floor", pov_plane({0, 1, 0}, -0.2), floor));

  // A box, scaled flat and turned on two axes.
  int red = add_material(s, "red", rgb({0.85, 0.25, 0.2}),
                         Finish().ambient(0.1).diffuse(0.7).phong(0.5).phong_size(40));
  s.objects.push_back(
      object("box", BoxDesc{{-1, -1, -1}, {1, 1, 1}}, red,
             chain({scale({0.9, 0.45, 0.6}), rotate({25, 40, 10}), translate({-3.0, 0.9, 1.6})})));

  // A closed cylinder tipped over and squashed across its axis.
  int blue = add_material(s, "blue", rgb({0.2, 0.6, 0.9}),
                          Finish().ambient(0.1).diffuse(0.7).specular(0.5).roughness(0.02));
  s.objects.push_back(
      object("cylinder", CylinderDesc{{0, -0.8, 0}, {0, 0.8, 0}, 0.5, false}, blue,
             chain({scale({1, 1, 0.5}), rotate({0, 30, 65}), translate({-1.1, 0.8, 1.8})})));

  // An open cylinder (a tube), tilted so its inside shows.
  int yellow = add_material(s, "yellow", rgb({0.95, 0.8, 0.3}),
                            Finish().ambient(0.15).diffuse(0.7).phong(0.4).phong_size(30));
  s.objects.push_back(object("tube", CylinderDesc{{0, 0, 0}, {0, 1.4, 0}, 0.45, true}, yellow,
                             chain({rotate({-40, 0, 15}), translate({0.9, 0, 1.4})})));

  // A closed cone lying on its side, stretched along its axis.
  int green = add_material(s, "green", rgb({0.3, 0.8, 0.35}),
                           Finish().ambient(0.1).diffuse(0.7).phong(0.6).phong_size(60));
  s.objects.push_back(object("cone", ConeDesc{{0, 0, 0}, 0.6, {0, 1, 0}, 0.15, false}, green,
                             chain({scale({1, 1.6, 1}), rotate({80, 0, 0}), rotate({0, -30, 0}),
                                    translate({2.9, 0.45, 1.8})})));

  // An open cone (a cup, wide end up), leaning over.
  int violet =
      add_material(s, "violet", rgb({0.7, 0.4, 0.85}), Finish().ambient(0.15).diffuse(0.7));
  s.objects.push_back(object("cup", ConeDesc{{0, 0, 0}, 0.25, {0, 0.8, 0}, 0.6, true}, violet,
                             chain({rotate({0, 0, -20}), translate({-2.0, 0, -0.9})})));

  // A torus stood up and squeezed.
  int orange = add_material(s, "orange", rgb({0.9, 0.55, 0.15}),
                            Finish().ambient(0.1).diffuse(0.7).phong(0.8).phong_size(80));
  s.objects.push_back(
      object("torus", TorusDesc{0.7, 0.22}, orange,
             chain({scale({1, 1, 0.6}), rotate({70, 20, 0}), translate({0.0, 0.85, -0.9})})));

  // A disc with a hole, tilted towards the camera.
  int white = add_material(s, "white", rgb({0.9, 0.9, 0.95}),
                           Finish().ambient(0.1).diffuse(0.7).specular(0.3).roughness(0.05));
  s.objects.push_back(
      object("disc", DiscDesc{{0, 0, 0}, {0, 1, 0}, 0.75, 0.35}, white,
             chain({scale({1.3, 1, 0.9}), rotate({-60, 0, 20}), translate({2.1, 0.85, -1.0})})));
  return s;
}

}  // namespace lucent
