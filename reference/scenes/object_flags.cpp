// C++ twin of reference/scenes/object_flags.pov: no_shadow, no_image and
// no_reflection spheres before a mirror wall, a double_illuminate disc lit
// from behind, an emissive sphere and a metallic, exponent-shaped reflector.
#include "reference/scenes/reference_scenes.h"
#include "reference/scenes/twin_helpers.h"

namespace lucent {

using namespace twin;

SceneDesc make_object_flags_scene() {
  SceneDesc s = begin_scene("reference/scenes/object_flags.pov",
                            camera({0, 2.2, -7}, {0, 0.9, 0}, 55.0), {0.1, 0.12, 0.18}, 5);
  s.lights.push_back(point_light({-3, 8, -5}, {1, 1, 1}));
  s.lights.push_back(point_light({2.5, 1.5, 2.5}, {0.9, 0.6, 0.3}));

  int floor = add_material(s, "floor", checker({0.85, 0.85, 0.8}, {0.25, 0.3, 0.35}, {}),
                           Finish().ambient(0.1).diffuse(0.7));
  s.objects.push_back(object("floor", pov_plane({0, 1, 0}, 0), floor));
  int mirror = add_material(s, "mirror", rgb({0.2, 0.2, 0.25}),
                            Finish().ambient(0.02).diffuse(0.1).reflection(Color(0.8)));
  s.objects.push_back(object("mirror wall", BoxDesc{{-6, 0, 3}, {6, 4, 3.2}}, mirror));

  auto plastic = [&](const char* name, const Color& c) {
    return add_material(s, name, rgb(c), Finish().ambient(0.1).diffuse(0.7).phong(0.4));
  };
  ObjectDesc red = object("no_shadow sphere", SphereDesc{{-2.6, 0.6, 0}, 0.6}, plastic("red", {0.9, 0.2, 0.15}));
  red.flags.no_shadow = true;
  s.objects.push_back(red);
  ObjectDesc green = object("no_image sphere", SphereDesc{{-1.1, 0.6, -0.6}, 0.6},
                            plastic("green", {0.2, 0.8, 0.25}));
  green.flags.no_image = true;
  s.objects.push_back(green);
  ObjectDesc blue = object("no_reflection sphere", SphereDesc{{0.4, 0.6, 0}, 0.6},
                           plastic("blue", {0.2, 0.35, 0.9}));
  blue.flags.no_reflection = true;
  s.objects.push_back(blue);

  int white = add_material(s, "white", rgb({0.95, 0.95, 0.9}), Finish().ambient(0.05).diffuse(0.8));
  ObjectDesc disc = object("double_illuminate disc", DiscDesc{{2.0, 1.0, 1.5}, {0, 0, -1}, 0.7, 0.0}, white);
  disc.flags.double_illuminate = true;
  s.objects.push_back(disc);

  int glow = add_material(s, "glow", rgb({1.0, 0.8, 0.3}), Finish().ambient(0).diffuse(0.2).emission(0.6));
  s.objects.push_back(object("emissive sphere", SphereDesc{{2.7, 0.45, -1.2}, 0.45}, glow));

  int gold = add_material(s, "gold", rgb({0.95, 0.7, 0.25}),
                          Finish()
                              .ambient(0.05)
                              .diffuse(0.3)
                              .specular(0.6)
                              .roughness(0.01)
                              .metallic(1.0)
                              .reflection(Color(0.1), Color(0.9))
                              .reflection_metallic(1.0)
                              .exponent(0.6));
  s.objects.push_back(object("gold sphere", SphereDesc{{1.1, 0.5, -1.8}, 0.5}, gold));
  return s;
}

}  // namespace lucent
