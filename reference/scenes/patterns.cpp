// C++ twin of reference/scenes/patterns.pov: five patterned spheres (marble
// with turbulence, wood, granite, agate with its default map, bozo) over a
// hexagon floor, and a box striped by a sine-wave gradient.
#include "reference/scenes/reference_scenes.h"
#include "reference/scenes/twin_helpers.h"

namespace lucent {

using namespace twin;

namespace {

// `color_map { [v rgb c] ... }`.
std::vector<PigmentMapEntry> color_map(std::initializer_list<std::pair<double, Color>> entries) {
  std::vector<PigmentMapEntry> map;
  for (const auto& [value, c] : entries)
    map.push_back({value, std::make_shared<PigmentDesc>(PigmentDesc::solid(c))});
  return map;
}

// `pigment { <kind> <modifiers> color_map { ... } <transforms> }`.
PigmentDesc pattern(PatternKind kind, std::vector<PigmentMapEntry> map, const Transform& t,
                    const PatternParams& params = {}) {
  PigmentDesc p;
  p.pattern = kind;
  p.params = params;
  p.map = std::move(map);
  p.transform = t;
  return p;
}

}  // namespace

SceneDesc make_patterns_scene() {
  SceneDesc s = begin_scene("reference/scenes/patterns.pov",
                            camera({0, 3.2, -9}, {0, 0.8, 0}, 50.0), {0.1, 0.12, 0.18});
  s.lights.push_back(point_light({-5, 9, -7}, {1, 1, 1}));
  const FinishDesc matte = Finish().ambient(0.15).diffuse(0.7);

  // Hexagon floor, three tones.
  int floor = add_material(
      s, "hexagon floor",
      pattern(PatternKind::Hexagon,
              color_map({{0, {0.75, 0.72, 0.65}}, {1, {0.35, 0.38, 0.45}}, {2, {0.55, 0.3, 0.25}}}),
              scale(0.6)),
      matte);
  s.objects.push_back(object("floor", pov_plane({0, 1, 0}, 0), floor));

  PatternParams marble_params;
  marble_params.turbulence = Vec3(0.8);
  int marble = add_material(
      s, "marble",
      pattern(
          PatternKind::Marble,
          color_map({{0, {0.95, 0.95, 0.92}}, {0.6, {0.75, 0.78, 0.82}}, {1, {0.15, 0.2, 0.35}}}),
          scale(0.6), marble_params),
      matte);
  s.objects.push_back(object("marble sphere", SphereDesc{{-3.4, 0.8, 0.4}, 0.8}, marble));

  PatternParams wood_params;
  wood_params.turbulence = Vec3(0.05);
  int wood = add_material(
      s, "wood",
      pattern(PatternKind::Wood,
              color_map({{0, {0.85, 0.6, 0.3}}, {0.7, {0.6, 0.35, 0.15}}, {1, {0.35, 0.18, 0.06}}}),
              chain({scale(0.15), rotate({70, 20, 0})}), wood_params),
      matte);
  s.objects.push_back(object("wood sphere", SphereDesc{{-1.7, 0.8, -0.6}, 0.8}, wood));

  int granite = add_material(s, "granite",
                             pattern(PatternKind::Granite,
                                     color_map({{0, {0.9, 0.88, 0.85}},
                                                {0.4, {0.55, 0.5, 0.5}},
                                                {0.55, {0.2, 0.15, 0.15}},
                                                {1, Color(0.0)}}),
                                     scale(1.5)),
                             matte);
  s.objects.push_back(object("granite sphere", SphereDesc{{0, 0.8, 0.6}, 0.8}, granite));

  // Agate without a map: POV-Ray's default agate colours.
  int agate = add_material(s, "agate", pattern(PatternKind::Agate, {}, scale(0.5)), matte);
  s.objects.push_back(object("agate sphere", SphereDesc{{1.7, 0.8, -0.6}, 0.8}, agate));

  int bozo = add_material(s, "bozo",
                          pattern(PatternKind::Bozo,
                                  color_map({{0, {0.1, 0.35, 0.1}},
                                             {0.5, {0.5, 0.7, 0.2}},
                                             {0.5, {0.9, 0.75, 0.2}},
                                             {1, {0.6, 0.4, 0.05}}}),
                                  scale(0.35)),
                          matte);
  s.objects.push_back(object("bozo sphere", SphereDesc{{3.4, 0.8, 0.4}, 0.8}, bozo));

  PatternParams stripes;
  stripes.wave = WaveType::Sine;
  stripes.frequency = 3.0;
  int box = add_material(
      s, "striped box",
      pattern(PatternKind::Gradient, color_map({{0, {0.2, 0.25, 0.6}}, {1, {0.9, 0.9, 0.95}}}),
              Transform(), stripes),
      matte);
  s.objects.push_back(object("striped box", BoxDesc{{-1.5, 0, 2.5}, {1.5, 1.2, 3}}, box));
  return s;
}

}  // namespace lucent
