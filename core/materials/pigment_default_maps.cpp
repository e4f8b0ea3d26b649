// POV-Ray 3.7's default colour maps, used when a pattern pigment has no map
// (pigment.cpp's default blend maps, as values and colours):
//   checker: blue at 0, green at 1; hexagon: blue, green, red at 0, 1, 2;
//   brick: mortar grey 0.5 at 0, brick <0.6, 0.15, 0.15> at 1;
//   bozo: white to 0.4, green 0.4-0.6, blue 0.6-0.8, red from 0.8 (hard steps);
//   wood: <0.666, 0.312, 0.2> below 0.6, <0.4, 0.1333, 0.066> above;
//   marble: <0.9, 0.8, 0.8> at 0 to <0.9, 0.08, 0.08> at 0.9, black above;
//   agate: six entries of browns and creams; radial: cyan, yellow, magenta,
//   cyan at 0, 0.333, 0.666, 1; everything else: black at 0 to white at 1.
#include "core/materials/pigment.h"

namespace lucent {

namespace {

struct Entry {
  double value;
  Color rgb;
};

std::vector<PigmentMapEntry> to_map(std::initializer_list<Entry> entries) {
  std::vector<PigmentMapEntry> map;
  for (const Entry& e : entries)
    map.push_back({e.value, std::make_shared<PigmentDesc>(PigmentDesc::solid(e.rgb))});
  return map;
}

}  // namespace

std::vector<PigmentMapEntry> default_pigment_map(PatternKind kind) {
  const Color red(1, 0, 0), green(0, 1, 0), blue(0, 0, 1), white(1), black(0);
  switch (kind) {
    case PatternKind::Solid:
      return {};
    case PatternKind::Checker:
      return to_map({{0.0, blue}, {1.0, green}});
    case PatternKind::Hexagon:
      return to_map({{0.0, blue}, {1.0, green}, {2.0, red}});
    case PatternKind::Brick:
      return to_map({{0.0, Color(0.5)}, {1.0, {0.6, 0.15, 0.15}}});
    case PatternKind::Bozo:
      return to_map(
          {{0.4, white}, {0.4, green}, {0.6, green}, {0.6, blue}, {0.8, blue}, {0.8, red}});
    case PatternKind::Wood:
      return to_map({{0.6, {0.666, 0.312, 0.2}}, {0.6, {0.4, 0.1333, 0.066}}});
    case PatternKind::Marble:
      return to_map({{0.0, {0.9, 0.8, 0.8}}, {0.9, {0.9, 0.08, 0.08}}, {0.9, black}});
    case PatternKind::Agate:
      return to_map({{0.0, white},
                     {0.5, {0.95, 0.75, 0.5}},
                     {0.5, {0.9, 0.7, 0.5}},
                     {0.6, {0.9, 0.7, 0.4}},
                     {0.6, {1.0, 0.7, 0.4}},
                     {1.0, {0.6, 0.3, 0.0}}});
    case PatternKind::Radial:
      return to_map({{0.0, {0, 1, 1}}, {0.333, {1, 1, 0}}, {0.666, {1, 0, 1}}, {1.0, {0, 1, 1}}});
    default:
      return to_map({{0.0, black}, {1.0, white}});
  }
}

}  // namespace lucent
